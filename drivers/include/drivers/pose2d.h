#pragma once

namespace drivers {

// A pose in the plane the robot drives on.
struct Pose2D {
  double x_m = 0.0;      // position along the frame's x axis (m)
  double y_m = 0.0;      // position along the frame's y axis (m)
  double yaw_rad = 0.0;  // heading, counter-clockwise from x (rad)
};

}  // namespace drivers
