#pragma once
// The object the viewpoint stack has committed to (paper 2, sec. 5) and the
// goal it computed behind it, for the stack's reports and the scenario
// assertions that read them.
#include <Eigen/Core>

#include "drivers/pose2d.h"

namespace nav {

struct CommittedTarget {
  int track_id = -1;                                   // the TargetTracker track
  Eigen::Vector3d centre_odom = Eigen::Vector3d::Zero();  // the estimate's middle (odom, m)
  Eigen::Vector3d min_odom = Eigen::Vector3d::Zero();     // its box in odom, axis-aligned (m)
  Eigen::Vector3d max_odom = Eigen::Vector3d::Zero();     // (m)
  drivers::Pose2D selected_at;  // the robot's odometry pose at selection: the frame of sec. 5's formula (m, rad)
  drivers::Pose2D goal;         // the viewpoint (odom; m, rad)
};

}  // namespace nav
