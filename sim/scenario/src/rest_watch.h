// When the robot comes to rest after moving, from base_link's planar speed
// between polls. One rule for every judge that asks "when it stopped"
// (stops_before_edge, visible/not_visible `at: rest`), so the verdict does
// not depend on the run's length (issue 12). Turning on the spot counts as
// at rest: only translation stops a robot short of something.
#pragma once

#include <Eigen/Core>

#include "drivers/sim_time.h"
#include "sim/judge.h"

namespace sim {

class RestWatch {
 public:
  static constexpr double kStillMps = 0.02;                                  // slower than this is still (m/s)
  static constexpr drivers::TimeNs kHoldNs = 300 * drivers::kNsPerMillisecond;  // for this long is at rest (ns)

  // Feeds one poll. True when, having moved, the robot has been still for
  // at least kHoldNs (at every such poll of a rest, not only the first).
  bool update(const PollInfo& poll) {
    began_now_ = false;
    const double speed = measure_speed(poll);
    if (speed < 0) return false;
    last_speed_mps_ = speed;
    if (speed > kStillMps) {
      moved_ = true;
      since_ns_ = -1;
      return false;
    }
    if (!moved_) return false;
    if (since_ns_ < 0) since_ns_ = poll.now_ns, began_now_ = true;
    return poll.now_ns - since_ns_ >= kHoldNs;
  }

  bool moved() const { return moved_; }
  // Start of the current still spell after moving (ns); -1: moving, or not yet moved.
  drivers::TimeNs since_ns() const { return since_ns_; }
  // The still spell began at the last update.
  bool began_now() const { return began_now_; }
  double last_speed_mps() const { return last_speed_mps_; }

 private:
  // base_link's planar speed since the previous poll (m/s); -1 at the first poll and when no time passed.
  double measure_speed(const PollInfo& poll) {
    const Eigen::Vector2d xy = poll.robot_pose.translation().head<2>();
    const drivers::TimeNs dt = poll.now_ns - last_ns_;
    const bool first = last_ns_ < 0;
    if (!first && dt == 0) return -1.0;
    const double speed = first ? -1.0 : (xy - last_xy_).norm() / drivers::ns_to_seconds(dt);
    last_xy_ = xy;
    last_ns_ = poll.now_ns;
    return speed;
  }

  bool moved_ = false;
  bool began_now_ = false;
  drivers::TimeNs since_ns_ = -1;
  Eigen::Vector2d last_xy_ = Eigen::Vector2d::Zero();  // base_link at the previous poll (world, m)
  drivers::TimeNs last_ns_ = -1;
  double last_speed_mps_ = 0.0;
};

}  // namespace sim
