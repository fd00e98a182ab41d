#pragma once
#include <string>

#include "drivers/pose2d.h"
#include "drivers/sim_time.h"

namespace drivers {

// Wheel odometry: the base pose integrated in the odom frame, and its twist.
struct Odometry {
  TimeNs stamp_ns = 0;                    // time of the measurement (ns)
  std::string frame = "odom";             // frame the pose is expressed in
  std::string child_frame = "base_link";  // frame whose pose this is
  Pose2D pose;                            // base pose in `frame` (m, rad)
  double linear_mps = 0.0;                // forward speed along base x (m/s)
  double angular_radps = 0.0;             // turn rate about base z (rad/s)
};

}  // namespace drivers
