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

// cos and sin of every beam's yaw for scans of one geometry. A scanner's
// beams keep their directions from scan to scan, so the 181 sines and
// cosines are computed once rather than per scan (a fifth of a map update).
class BeamDirections {
 public:
  // Recomputes the table only when the scan's geometry differs from the
  // one it holds; the values are those project_scan would compute.
  void update(const drivers::LaserScan& scan);
  double yaw(std::size_t beam) const { return yaw_[beam]; }  // (rad)
  double cos(std::size_t beam) const { return cos_[beam]; }  // (1)
  double sin(std::size_t beam) const { return sin_[beam]; }  // (1)

 private:
  double angle_min_rad_ = 0.0;        // the geometry the table is for (rad)
  double angle_increment_rad_ = 0.0;  // (rad)
  std::vector<double> yaw_, cos_, sin_;
};

// Equation (3) of the first paper for every beam of `scan`:
//   p_i = R_y(theta_pitch) (d_i cos theta_yaw,i, d_i sin theta_yaw,i, 0)^T + t_s.
std::vector<ScanPoint> project_scan(const drivers::LaserScan& scan, const LaserMount& mount);
// The same into `out` (its storage reused), the beams' directions from
// `directions` (updated for the scan's geometry first): the same points.
void project_scan(const drivers::LaserScan& scan, const LaserMount& mount, BeamDirections* directions,
                  std::vector<ScanPoint>* out);

}  // namespace perception
