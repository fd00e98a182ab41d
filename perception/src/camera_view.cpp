#include "perception/camera_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace perception {
namespace {

double tan_half_deg(double fov_deg) { return std::tan(fov_deg * std::numbers::pi / 360.0); }

}  // namespace

CameraView::CameraView() : CameraView(from_mount(CameraMount{}, FusionConfig{}.near_cut_m, FusionConfig{}.far_cut_m)) {}

CameraView::CameraView(const Eigen::Isometry3d& optical_in_base, double baseline_m, double tan_x_min, double tan_x_max,
                       double tan_y_min, double tan_y_max, double near_m, double far_m) {
  if (!(tan_x_min < tan_x_max) || !(tan_y_min < tan_y_max) || !(near_m >= 0.0 && near_m < far_m) || !(baseline_m >= 0.0)) {
    throw std::invalid_argument("CameraView: expected tan_min < tan_max, 0 <= near < far and baseline >= 0");
  }
  const Eigen::Matrix3d r = optical_in_base.linear();
  const Eigen::Vector3d t = optical_in_base.translation();
  origin_ = t;
  // A half-space n_o . q + d_o >= 0 in the optical frame, q = R^T (p - t),
  // is (R n_o) . p - (R n_o) . t + d_o >= 0 in base_link.
  const auto add = [&](const Eigen::Vector3d& n_optical, double d_optical, bool side) {
    const Eigen::Vector3d n = r * n_optical;
    const double norm = n.norm();
    planes_.push_back({n / norm, (d_optical - n.dot(t)) / norm, side});
  };
  // Left camera: tan_x_min z <= x <= tan_x_max z, likewise in y.
  add({1, 0, -tan_x_min}, 0.0, true);
  add({-1, 0, tan_x_max}, 0.0, true);
  add({0, 1, -tan_y_min}, 0.0, false);
  add({0, -1, tan_y_max}, 0.0, false);
  if (baseline_m > 0.0) {
    // The right camera, rectified: x - b in place of x, the same y and z, so
    // only its side edges add to the left one's.
    add({1, 0, -tan_x_min}, -baseline_m, true);
    add({-1, 0, tan_x_max}, baseline_m, true);
  }
  add({0, 0, 1}, -near_m, false);
  add({0, 0, -1}, far_m, false);
}

CameraView CameraView::from_mount(const CameraMount& mount, double near_m, double far_m) {
  const double tx = tan_half_deg(mount.hfov_deg), ty = tan_half_deg(mount.vfov_deg);
  return CameraView(mount.optical_in_base, mount.baseline_m, -tx, tx, -ty, ty, near_m, far_m);
}

CameraView CameraView::from_frame(const CameraMount& mount, const drivers::StereoFrame& frame, double near_m,
                                  double far_m) {
  if (!(frame.fx > 0.0) || !(frame.fy > 0.0) || frame.width < 2 || frame.height < 2) {
    throw std::invalid_argument("CameraView::from_frame: the frame has no intrinsics");
  }
  const double w = static_cast<double>(frame.width - 1), h = static_cast<double>(frame.height - 1);
  return CameraView(mount.optical_in_base, frame.baseline_m, -frame.cx / frame.fx, (w - frame.cx) / frame.fx,
                    -frame.cy / frame.fy, (h - frame.cy) / frame.fy, near_m, far_m);
}

bool CameraView::in_view(const Eigen::Vector3d& p) const {
  return std::all_of(planes_.begin(), planes_.end(), [&](const HalfSpace& h) { return h.n.dot(p) + h.d >= 0.0; });
}

std::optional<HeightRange> CameraView::visible_heights(double x, double y) const {
  // Each half-space is a z + c >= 0 along the vertical through (x, y): a
  // bound on z, or (a = 0, a vertical plane) all of it or none.
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (const HalfSpace& h : planes_) {
    const double a = h.n.z(), c = h.n.x() * x + h.n.y() * y + h.d;
    if (std::fabs(a) < 1e-12) {
      if (c < 0.0) return std::nullopt;
    } else if (a > 0.0) {
      lo = std::max(lo, -c / a);
    } else {
      hi = std::min(hi, -c / a);
    }
  }
  if (!(lo <= hi)) return std::nullopt;
  return HeightRange{lo, hi};
}

std::optional<double> CameraView::lowest_visible_z(double x, double y) const {
  const auto r = visible_heights(x, y);
  if (!r) return std::nullopt;
  return r->min_z_m;
}

std::optional<double> CameraView::highest_visible_z(double x, double y) const {
  const auto r = visible_heights(x, y);
  if (!r) return std::nullopt;
  return r->max_z_m;
}

double CameraView::side_margin_m(const Eigen::Vector3d& p) const {
  double margin = std::numeric_limits<double>::infinity();
  for (const HalfSpace& h : planes_) {
    if (h.side) margin = std::min(margin, h.n.dot(p) + h.d);
  }
  return margin;
}

SensorView sensor_view(const CameraMount& camera, const FusionConfig& fusion, const LaserMount& laser) {
  return SensorView{CameraView::from_mount(camera, fusion.near_cut_m, fusion.far_cut_m), laser.translation.z(),
                    fusion.laser_priority_radius_m, laser.translation.head<2>()};
}

SensorView sensor_view(const CameraMount& camera, const drivers::StereoFrame& frame, const FusionConfig& fusion,
                       const LaserMount& laser) {
  return SensorView{CameraView::from_frame(camera, frame, fusion.near_cut_m, fusion.far_cut_m), laser.translation.z(),
                    fusion.laser_priority_radius_m, laser.translation.head<2>()};
}

}  // namespace perception
