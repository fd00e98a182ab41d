#include "end_pose.h"

#include <algorithm>
#include <cmath>

#include "judge_text.h"

namespace sim {

using text::fmt;

void EndPosePath::add(const PollInfo& poll) {
  const Eigen::Vector3d t = poll.robot_pose.translation();
  path_.push_back({poll.now_ns, {t.x(), t.y(), drivers::yaw_of(poll.robot_pose)}});
}

void EndPosePath::judge(const drivers::Pose2D& expected, const EndPoseTolerance& tol, const std::string& what, Verdict& verdict) {
  const auto distance = [&](const Sample& s) { return std::hypot(s.pose.x_m - expected.x_m, s.pose.y_m - expected.y_m); };
  const auto yaw_error = [&](const Sample& s) { return std::fabs(drivers::angle_diff(s.pose.yaw_rad, expected.yaw_rad)); };
  const auto within = [&](const Sample& s) { return distance(s) <= tol.position_m && yaw_error(s) <= tol.yaw_rad; };
  first_arrival_ns_ = -1;
  for (const Sample& s : path_) {
    if (within(s)) {
      first_arrival_ns_ = s.t_ns;
      break;
    }
  }
  const std::string target = what + " (" + fmt(expected.x_m) + ", " + fmt(expected.y_m) + ", yaw " + fmt(expected.yaw_rad) + ")";
  const std::string tolerance = "tolerance " + fmt(tol.position_m) + " m, " + fmt(tol.yaw_rad) + " rad";
  if (path_.empty()) {
    verdict.fail("no pose was polled");
    return;
  }
  const Sample& last = path_.back();
  const std::string off = fmt(distance(last)) + " m, " + fmt(yaw_error(last)) + " rad off";
  if (within(last)) {
    verdict.pass("ended at " + target + ", " + off + "; first there at " + text::seconds(first_arrival_ns_));
  } else if (first_arrival_ns_ >= 0) {
    // Got there and left: the robot must still be at the pose when the run ends (issue 13).
    first_arrival_ns_ = -1;
    verdict.fail("reached " + target + " and left it: the run ended " + off + " (" + tolerance + ")");
  } else {
    double closest = distance(path_.front());
    for (const Sample& s : path_) closest = std::min(closest, distance(s));
    verdict.fail("never at " + target + ": the run ended " + off + ", closest " + fmt(closest) + " m (" + tolerance + ")");
  }
}

}  // namespace sim
