#pragma once
// STAND-IN (scenarios branch): the committed target as COMMON.md fixes it,
// so the scenario plumbing can be built before the lead's viewpoint stack
// lands; the lead's version of this header replaces it on merge.
#include <Eigen/Core>

#include "drivers/pose2d.h"

namespace nav {

// The object the viewpoint stack has committed to (paper 2, sec. 5: "the
// object selected"), tracked in the odometry frame (= the start pose frame).
struct CommittedTarget {
  int track_id = -1;                                      // the tracker's id of the object
  Eigen::Vector3d centre_odom = Eigen::Vector3d::Zero();  // estimated centre (odom, m)
  Eigen::Vector3d min_odom = Eigen::Vector3d::Zero();     // estimated extent, lower corner (odom, m)
  Eigen::Vector3d max_odom = Eigen::Vector3d::Zero();     // estimated extent, upper corner (odom, m)
  drivers::Pose2D selected_at;                            // the robot's odometry pose when it selected the object
  drivers::Pose2D goal;                                   // the viewpoint computed from it (odom, m, rad)
};

}  // namespace nav
