#include "perception/laser_projection.h"

#include <cmath>

namespace perception {

std::vector<ScanPoint> project_scan(const drivers::LaserScan& scan, const LaserMount& mount) {
  std::vector<ScanPoint> out(scan.ranges_m.size());
  const double c = std::cos(scan.pitch_rad), s = std::sin(scan.pitch_rad);
  for (std::size_t i = 0; i < out.size(); ++i) {
    ScanPoint& q = out[i];
    q.range_m = scan.ranges_m[i];
    q.yaw_rad = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    q.max_range = q.range_m >= scan.range_max_m || q.range_m < scan.range_min_m;
    const double x = q.range_m * std::cos(q.yaw_rad), y = q.range_m * std::sin(q.yaw_rad);
    // R_y(pitch) applied to (x, y, 0).
    q.p = Eigen::Vector3d(c * x, y, -s * x) + mount.translation;
  }
  return out;
}

}  // namespace perception
