#include "stack_inputs.h"

#include <cmath>

#include "drivers/message_queue.h"

namespace rosio::detail {
namespace {

// A joint sample this near a scan's centre beam is its reading (the
// simulator stamps it exactly there; a float32 time_increment may move the
// recomputed centre by a nanosecond or so). Farther, the pitch is
// interpolated between the samples around it, as for a real servo's
// joint_states at their own rate.
constexpr drivers::TimeNs kSameReadingNs = drivers::kNsPerMillisecond;
constexpr drivers::TimeNs kKeepPitchNs = drivers::kNsPerSecond;

}  // namespace

void StackInputs::on_scan(const sensor_msgs::LaserScan& m) {
  unpaired_.push_back(from_msg(m, config_.topics.scan));
  pair_scans();
}

void StackInputs::on_joints(const sensor_msgs::JointState& m) {
  for (std::size_t i = 0; i < m.name.size(); ++i) {
    if (m.name[i] != config_.tilt_joint) continue;
    if (i >= m.position.size()) throw MessageError(config_.topics.joint_states, "a JointState naming " + m.name[i] + " without its position");
    const drivers::TimeNs t = from_ros_time(m.header.stamp);
    if (!pitches_.empty() && t < pitches_.back().first) return;  // stamps never go back
    pitches_.emplace_back(t, m.position[i]);
    while (pitches_.front().first < t - kKeepPitchNs) pitches_.pop_front();
  }
  pair_scans();
}

void StackInputs::pair_scans() {
  while (!unpaired_.empty() && !pitches_.empty()) {
    drivers::LaserScan& s = unpaired_.front();
    const drivers::TimeNs mid = drivers::scan_middle_ns(s);
    if (pitches_.back().first < mid - kSameReadingNs) return;  // its pitch is still to come
    // The nearest sample, or the two around the centre beam.
    std::size_t k = 0;
    while (k + 1 < pitches_.size() && pitches_[k + 1].first <= mid) ++k;
    const auto& a = pitches_[k];
    if (std::llabs(a.first - mid) <= kSameReadingNs) {
      const bool next_nearer = k + 1 < pitches_.size() && std::llabs(pitches_[k + 1].first - mid) < std::llabs(a.first - mid);
      s.pitch_rad = next_nearer ? pitches_[k + 1].second : a.second;
    } else if (k + 1 < pitches_.size() && a.first <= mid) {
      const auto& b = pitches_[k + 1];
      const double f = static_cast<double>(mid - a.first) / static_cast<double>(b.first - a.first);
      s.pitch_rad = a.second + f * (b.second - a.second);
    } else if (k + 1 < pitches_.size() && std::llabs(pitches_[k + 1].first - mid) <= kSameReadingNs) {
      s.pitch_rad = pitches_[k + 1].second;
    } else {
      s.pitch_rad = a.second;  // before the first sample kept: the oldest reading
    }
    scans_.push_back(std::move(s));
    unpaired_.pop_front();
  }
}

bool StackInputs::next_scan(drivers::LaserScan* out) { return drivers::pop_oldest(&scans_, out); }

void StackInputs::on_disparity(const stereo_msgs::DisparityImage& m) {
  const drivers::TimeNs t = from_ros_time(m.header.stamp);
  parts_[t].disparity = m;
  have_[t] |= 1;
  assemble(t);
}

void StackInputs::on_info(const sensor_msgs::CameraInfo& m) {
  const drivers::TimeNs t = from_ros_time(m.header.stamp);
  parts_[t].info = m;
  have_[t] |= 2;
  assemble(t);
}

void StackInputs::on_cloud(const sensor_msgs::PointCloud2& m) {
  const drivers::TimeNs t = from_ros_time(m.header.stamp);
  parts_[t].cloud = m;
  have_[t] |= 4;
  assemble(t);
}

// A frame is whole once its disparity, intrinsics and cloud (one stamp) are
// in; older incomplete ones are dropped then, as a driver's synchronizer does.
void StackInputs::assemble(drivers::TimeNs stamp) {
  if (have_[stamp] != 7) return;
  frames_.push_back(from_msgs(parts_[stamp], {config_.topics.disparity, config_.topics.camera_info, config_.topics.points}));
  parts_.erase(parts_.begin(), parts_.upper_bound(stamp));
  have_.erase(have_.begin(), have_.upper_bound(stamp));
}

bool StackInputs::next_frame(drivers::StereoFrame* out) { return drivers::pop_oldest(&frames_, out); }

void StackInputs::on_odometry(const nav_msgs::Odometry& m) { history_.push(from_msg(m)); }

}  // namespace rosio::detail
