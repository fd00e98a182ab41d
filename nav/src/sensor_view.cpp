#include "nav/sensor_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nav {

SensorView SensorView::planar_laser(const PlanarLaserView& laser) {
  if (!(laser.angle_max_rad >= laser.angle_min_rad)) throw std::invalid_argument("SensorView: laser aperture is empty");
  if (!(laser.range_m >= 0.0)) throw std::invalid_argument("SensorView: negative laser range");
  SensorView v;
  v.kind_ = Kind::kPlanarLaser;
  v.laser_ = laser;
  v.laser_range2_ = laser.range_m * laser.range_m;
  return v;
}

SensorView SensorView::camera(const CameraView& camera) {
  const double pi = 3.14159265358979323846;
  if (!(camera.hfov_rad > 0.0 && camera.hfov_rad < pi) || !(camera.vfov_rad > 0.0 && camera.vfov_rad < pi)) {
    throw std::invalid_argument("SensorView: camera field of view outside (0, pi)");
  }
  if (!(camera.far_m > camera.near_m)) throw std::invalid_argument("SensorView: camera far must be beyond near");
  SensorView v;
  v.kind_ = Kind::kCamera;
  v.camera_ = camera;
  // The frustum's half-spaces n . p <= d in the optical frame (z forward):
  // near, far, right, left, down, up; then moved into base_link.
  const double th = std::tan(0.5 * camera.hfov_rad);
  const double tv = std::tan(0.5 * camera.vfov_rad);
  const std::array<Eigen::Vector3d, 6> n_opt = {
      Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 0, 1),  Eigen::Vector3d(1, 0, -th).normalized(),
      Eigen::Vector3d(-1, 0, -th).normalized(), Eigen::Vector3d(0, 1, -tv).normalized(), Eigen::Vector3d(0, -1, -tv).normalized()};
  const std::array<double, 6> d_opt = {-camera.near_m, camera.far_m, 0.0, 0.0, 0.0, 0.0};
  const Eigen::Matrix3d r = camera.optical_in_base.linear();
  const Eigen::Vector3d t = camera.optical_in_base.translation();
  for (std::size_t k = 0; k < 6; ++k) {
    // p_opt = R^T (p - t): n . p_opt <= d  <=>  (R n) . p <= d + (R n) . t.
    v.normals_[k] = r * n_opt[k];
    v.offsets_[k] = d_opt[k] + v.normals_[k].dot(t);
  }
  return v;
}

bool SensorView::observes(double x_m, double y_m, double z0_m, double z1_m, double tolerance_m) const {
  switch (kind_) {
    case Kind::kEverything:
      return true;
    case Kind::kPlanarLaser: {
      const double h = laser_.origin_base.z();
      if (z1_m < h - tolerance_m || z0_m > h + tolerance_m) return false;  // the fan is one height
      const double dx = x_m - laser_.origin_base.x();
      const double dy = y_m - laser_.origin_base.y();
      const double reach = laser_.range_m + tolerance_m;
      if (dx * dx + dy * dy > reach * reach) return false;
      const double bearing = std::atan2(dy, dx);
      return bearing >= laser_.angle_min_rad && bearing <= laser_.angle_max_rad;
    }
    case Kind::kCamera: {
      // Clip the vertical segment by each half-space (Liang-Barsky in z).
      double lo = z0_m;
      double hi = z1_m;
      for (std::size_t k = 0; k < 6; ++k) {
        const Eigen::Vector3d& n = normals_[k];
        const double rest = offsets_[k] + tolerance_m - n.x() * x_m - n.y() * y_m;  // n_z z <= rest
        if (std::fabs(n.z()) < 1e-12) {
          if (rest < 0.0) return false;
        } else if (n.z() > 0.0) {
          hi = std::min(hi, rest / n.z());
        } else {
          lo = std::max(lo, rest / n.z());
        }
        if (lo > hi) return false;
      }
      return true;
    }
  }
  return false;
}

PlanarLaserView planar_laser_view(const drivers::LaserScan& scan, const Eigen::Vector3d& origin_base) {
  PlanarLaserView v;
  v.origin_base = origin_base;
  const std::size_t beams = scan.ranges_m.size();
  v.angle_min_rad = scan.angle_min_rad;
  v.angle_max_rad = scan.angle_min_rad + scan.angle_increment_rad * static_cast<double>(beams > 0 ? beams - 1 : 0);
  if (v.angle_max_rad < v.angle_min_rad) std::swap(v.angle_min_rad, v.angle_max_rad);
  v.range_m = scan.range_max_m;
  return v;
}

CameraView camera_view(const drivers::StereoFrame& frame, const Eigen::Isometry3d& optical_in_base, double near_m,
                       double far_m) {
  CameraView v;
  v.optical_in_base = optical_in_base;
  if (frame.fx > 0.0 && frame.fy > 0.0 && frame.width > 0 && frame.height > 0) {
    v.hfov_rad = 2.0 * std::atan(0.5 * static_cast<double>(frame.width) / frame.fx);
    v.vfov_rad = 2.0 * std::atan(0.5 * static_cast<double>(frame.height) / frame.fy);
  }
  v.near_m = near_m;
  v.far_m = far_m;
  return v;
}

}  // namespace nav
