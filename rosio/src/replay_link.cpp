// The stack's drivers fed from a bag that `nodsim run --ros --record` wrote:
// each recorded message in order, an instant at each recorded lockstep
// message, so the stack sees what it saw live, when it saw it.
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <deque>
#include <memory>

#include "bag_writer.h"
#include "lockstep.h"
#include "rosio/stack_link.h"
#include "stack_inputs.h"

namespace rosio {
namespace {

class ReplayLink : public StackLink {
 public:
  ReplayLink(const std::string& path, const RosConfig& config, const std::string& record)
      : path_(path), config_(config), inputs_(config, {[this](const drivers::VelocityCommand& c) { on_velocity(c); },
                                                       [this](const drivers::ServoCommand& c) { on_servo(c); }}),
        out_(record) {
    try {
      bag_.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
      throw MessageError(path, std::string("cannot read the bag: ") + e.what());
    }
    const RosTopics& t = config.topics;
    view_ = std::make_unique<rosbag::View>(
        bag_, rosbag::TopicQuery({t.scan, t.joint_states, t.disparity, t.camera_info, t.points, t.odom, t.desired, t.goal, t.lockstep}));
    if (view_->size() == 0) throw MessageError(path, "no messages on the stack's input topics (" + t.lockstep + ", " + t.scan + ", ...)");
    it_ = view_->begin();
  }

  drivers::LaserDriver& laser() override { return inputs_; }
  drivers::StereoDriver& stereo() override { return inputs_; }
  drivers::BaseDriver& base() override { return inputs_; }

  // rosbag orders messages by time only, so the lockstep message of t may
  // come before the sensor messages recorded at t, and the run's final
  // message (also at its last instant) before them too: every message of
  // the same time is read before the first instant of that time is handed
  // over, and checked against its counts.
  std::optional<Instant> next() override {
    while (pending_.empty()) {
      if (it_ == view_->end()) {
        throw MessageError(path_, "the bag ends at t=" + std::to_string(drivers::ns_to_seconds(now_)) + " s before the run's end (no final " +
                                      config_.topics.lockstep + " message with end=1: a recording cut short?)");
      }
      const ros::Time t = it_->getTime();
      take(*it_);
      ++it_;
      if (pending_.empty()) continue;
      for (; it_ != view_->end() && it_->getTime() == t; ++it_) take(*it_);
    }
    const std::vector<std::int64_t> l = pending_.front();
    pending_.pop_front();
    if (l[7] != 0) return std::nullopt;
    check_counts(l);
    Instant i;
    i.now_ns = now_ = l[0];
    i.goal = goal_;
    goal_.reset();
    i.desired = std::move(desired_);
    desired_.clear();
    return i;
  }

  void done(drivers::TimeNs, drivers::TimeNs, const drivers::StackReport&) override {}

 private:
  template <class M>
  boost::shared_ptr<M> as(const rosbag::MessageInstance& m) const {
    boost::shared_ptr<M> p = m.instantiate<M>();
    if (!p) {
      throw MessageError(path_ + ": " + m.getTopic(), "holds " + m.getDataType() + ", expected " + ros::message_traits::DataType<M>::value());
    }
    return p;
  }

  void take(const rosbag::MessageInstance& m) {
    if (m.getTopic() == config_.topics.lockstep) pending_.push_back(counters_of(*as<std_msgs::Int64MultiArray>(m), detail::kLockstepLabels, m.getTopic()));
    else feed(m);
  }

  void feed(const rosbag::MessageInstance& m) {
    const RosTopics& t = config_.topics;
    const std::string& topic = m.getTopic();
    if (topic == t.scan) {
      inputs_.on_scan(*as<sensor_msgs::LaserScan>(m));
      ++fed_.scans;
    } else if (topic == t.joint_states) {
      inputs_.on_joints(*as<sensor_msgs::JointState>(m));
      ++fed_.joints;
    } else if (topic == t.disparity) {
      inputs_.on_disparity(*as<stereo_msgs::DisparityImage>(m));
      ++fed_.frames;
    } else if (topic == t.camera_info) {
      inputs_.on_info(*as<sensor_msgs::CameraInfo>(m));
    } else if (topic == t.points) {
      inputs_.on_cloud(*as<sensor_msgs::PointCloud2>(m));
    } else if (topic == t.odom) {
      inputs_.on_odometry(*as<nav_msgs::Odometry>(m));
      ++fed_.odometry;
    } else if (topic == t.desired) {
      desired_.push_back(from_msg(*as<geometry_msgs::TwistStamped>(m), t.desired));
      ++fed_.desired;
    } else if (topic == t.goal) {
      goal_ = from_msg(*as<geometry_msgs::PoseStamped>(m), t.goal);
      ++fed_.goal;
    }
  }

  void check_counts(const std::vector<std::int64_t>& l) const {
    const RosTopics& t = config_.topics;
    const std::vector<std::pair<std::string, std::int64_t>> have = {
        {t.scan, fed_.scans}, {t.joint_states, fed_.joints}, {t.disparity, fed_.frames}, {t.odom, fed_.odometry}, {t.desired, fed_.desired}, {t.goal, fed_.goal}};
    for (std::size_t k = 0; k < have.size(); ++k) {
      if (have[k].second < l[k + 1]) {
        throw MessageError(path_ + ": " + have[k].first, std::to_string(have[k].second) + " messages by t=" + std::to_string(drivers::ns_to_seconds(l[0])) +
                                                         " s where the simulator sent " + std::to_string(l[k + 1]) + " (a bag with topics left out?)");
      }
    }
  }

  void on_velocity(const drivers::VelocityCommand& c) {
    count_command(now_, c);
    out_.write(config_.topics.cmd_vel, now_, to_twist(c));
  }
  void on_servo(const drivers::ServoCommand& c) { out_.write(config_.topics.servo, now_, to_msg(c)); }

  std::string path_;
  RosConfig config_;
  detail::StackInputs inputs_;
  detail::BagWriter out_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  std::optional<drivers::Pose2D> goal_;
  std::vector<drivers::VelocityCommand> desired_;
  detail::InputCounts fed_;
  std::deque<std::vector<std::int64_t>> pending_;  // lockstep messages read, not yet handed over
  drivers::TimeNs now_ = 0;
};

}  // namespace

std::unique_ptr<StackLink> make_replay_link(const std::string& bag, const RosConfig& config, const std::string& record) {
  return std::make_unique<ReplayLink>(bag, config, record);
}

}  // namespace rosio
