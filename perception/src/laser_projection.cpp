#include "perception/laser_projection.h"

#include <cmath>

namespace perception {

void BeamDirections::update(const drivers::LaserScan& scan) {
  const std::size_t n = scan.ranges_m.size();
  if (n == yaw_.size() && scan.angle_min_rad == angle_min_rad_ && scan.angle_increment_rad == angle_increment_rad_) return;
  angle_min_rad_ = scan.angle_min_rad;
  angle_increment_rad_ = scan.angle_increment_rad;
  yaw_.resize(n);
  cos_.resize(n);
  sin_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    yaw_[i] = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    cos_[i] = std::cos(yaw_[i]);
    sin_[i] = std::sin(yaw_[i]);
  }
}

void project_scan(const drivers::LaserScan& scan, const LaserMount& mount, BeamDirections* directions,
                  std::vector<ScanPoint>* out) {
  directions->update(scan);
  out->resize(scan.ranges_m.size());
  const double c = std::cos(scan.pitch_rad), s = std::sin(scan.pitch_rad);
  for (std::size_t i = 0; i < out->size(); ++i) {
    ScanPoint& q = (*out)[i];
    q.range_m = scan.ranges_m[i];
    q.yaw_rad = directions->yaw(i);
    q.max_range = q.range_m >= scan.range_max_m || q.range_m < scan.range_min_m;
    const double x = q.range_m * directions->cos(i), y = q.range_m * directions->sin(i);
    // R_y(pitch) applied to (x, y, 0).
    q.p = Eigen::Vector3d(c * x, y, -s * x) + mount.translation;
  }
}

std::vector<ScanPoint> project_scan(const drivers::LaserScan& scan, const LaserMount& mount) {
  BeamDirections directions;
  std::vector<ScanPoint> out;
  project_scan(scan, mount, &directions, &out);
  return out;
}

}  // namespace perception
