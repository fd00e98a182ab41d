#pragma once
#include <Eigen/Core>
#include <vector>

#include "drivers/laser_scan.h"

namespace perception {

// Where the pitching scanner sits on the robot: t_s of equation (3), the
// pitch axis's position in base_link (first paper, section 3.3). The scanner
// faces the driving direction, so no further rotation is needed.
struct LaserMount {
  Eigen::Vector3d translation{0.12, 0.0, 0.357};  // t_s in base_link (m)
};

// One beam of a pitched scan as a 3D point in base_link.
struct ScanPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // equation (3) (m)
  double range_m = 0.0;                          // d_i (m)
  double yaw_rad = 0.0;                          // theta_yaw,i (rad)
  bool max_range = false;                        // no return: p is where the beam would end
};

// Equation (3) of the first paper for every beam of `scan`:
//   p_i = R_y(theta_pitch) (d_i cos theta_yaw,i, d_i sin theta_yaw,i, 0)^T + t_s.
std::vector<ScanPoint> project_scan(const drivers::LaserScan& scan, const LaserMount& mount);

}  // namespace perception
