#pragma once
// What ends_at and ends_at_viewpoint share: base_link's pose at every poll,
// judged at the end against an expected pose (position and heading). The
// whole path is kept because ends_at_viewpoint may learn its expected pose
// only late (the stack's selection) and still reports the first arrival.
#include <string>
#include <vector>

#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "sim/judge.h"

namespace sim {

struct EndPoseTolerance {
  double position_m = 0.3;  // (m), in the floor plane
  double yaw_rad = 0.5;     // (rad), on the wrapped heading difference
};

class EndPosePath {
 public:
  void add(const PollInfo& poll);
  // Judges the last pose against `expected` (world) and remembers the first
  // poll within tolerance; `what` names the pose in the messages ("the pose
  // (1.0, 2.0, 3.14)", "the viewpoint behind 'box'").
  void judge(const drivers::Pose2D& expected, const EndPoseTolerance& tol, const std::string& what, Verdict& verdict);
  // The first poll within tolerance of the pose judged (ns); -1: none, or not judged yet.
  drivers::TimeNs first_arrival_ns() const { return first_arrival_ns_; }

 private:
  struct Sample {
    drivers::TimeNs t_ns;
    drivers::Pose2D pose;  // base_link in the world (m, rad)
  };
  std::vector<Sample> path_;
  drivers::TimeNs first_arrival_ns_ = -1;
};

}  // namespace sim
