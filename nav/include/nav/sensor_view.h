#pragma once
// What a sensor currently observes, for the local costmap (paper 2, section
// 4 and Table 1: "observation persistence" and ray-trace clearing). The
// costmap forgets an old mark by time only where some sensor observes the
// cell now at the height that marked it; elsewhere (below the level laser,
// outside the camera's 20 deg frustum) nothing can confirm or deny the
// obstacle, so it is kept. This is not in the paper or costmap_2d, whose
// persistence is by time alone (see local_costmap.h).
//
// Three view models, all in base_link:
// - everything: observes every cell at every height (costmap_2d's and this
//   costmap's old behaviour: time alone forgets, rays clear at any height);
// - a planar laser: a horizontal fan at the origin's height, between two
//   bearings and up to a range;
// - a camera frustum: the optical frame (z forward, x right, y down), the
//   horizontal and vertical fields of view and the depth range [near, far]
//   (the fusion's near and far cut: points outside never reach the costmap).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "drivers/laser_scan.h"
#include "drivers/stereo_frame.h"

namespace nav {

// A level planar scanner (the viewpoint stack holds its laser level).
struct PlanarLaserView {
  Eigen::Vector3d origin_base{0.12, 0.0, 0.357};  // scan centre in base_link; z is the plane's height (m)
  double angle_min_rad = -1.5707963267948966;     // first beam's bearing, CCW from base_link x (rad)
  double angle_max_rad = 1.5707963267948966;      // last beam's bearing (rad)
  double range_m = 8.0;                            // the scanner's maximum range (m)
};

// A pinhole camera's frustum, symmetric about the optical axis.
struct CameraView {
  Eigen::Isometry3d optical_in_base = Eigen::Isometry3d::Identity();  // optical frame in base_link (m)
  double hfov_rad = 0.3490658503988659;  // full horizontal field of view (rad), the Pioneer's 20 deg
  double vfov_rad = 0.26296457712261384;  // full vertical field of view (rad), 320 x 240 pixels at 20 deg: 2 atan(0.75 tan 10 deg)
  double near_m = 0.4;                   // depths (optical z) below this are not observed (m)
  double far_m = 5.0;                    // ... nor beyond this (m)
};

class SensorView {
 public:
  enum class Kind { kEverything, kPlanarLaser, kCamera };

  SensorView() = default;  // everything
  static SensorView everything() { return SensorView(); }
  // @throws std::invalid_argument on an empty aperture, a negative range or
  // fields of view outside (0, pi).
  static SensorView planar_laser(const PlanarLaserView& laser);
  static SensorView camera(const CameraView& camera);

  Kind kind() const { return kind_; }
  const PlanarLaserView& laser() const { return laser_; }
  const CameraView& camera() const { return camera_; }

  // True when some point of the vertical segment from (x, y, z0) to
  // (x, y, z1) in base_link (z0 <= z1) is in the view grown by tolerance_m
  // (vertically for the laser's plane, along the planes' normals for the
  // frustum). O(1): the frustum's six planes clip the segment.
  bool observes(double x_m, double y_m, double z0_m, double z1_m, double tolerance_m) const;

 private:
  Kind kind_ = Kind::kEverything;
  PlanarLaserView laser_;
  CameraView camera_;
  double laser_range2_ = 0.0;  // (m^2)
  // Camera: unit normals n and offsets d of the half-spaces n . p <= d in base_link.
  std::array<Eigen::Vector3d, 6> normals_{};
  std::array<double, 6> offsets_{};
};

// The view of a level scan taken at `origin_base` (the laser mount's t_s):
// its first and last beams' bearings and its maximum range.
PlanarLaserView planar_laser_view(const drivers::LaserScan& scan, const Eigen::Vector3d& origin_base);
// The frustum of a stereo frame's left camera from its intrinsics: hfov =
// 2 atan(width / 2 fx), vfov = 2 atan(height / 2 fy).
CameraView camera_view(const drivers::StereoFrame& frame, const Eigen::Isometry3d& optical_in_base, double near_m,
                       double far_m);

}  // namespace nav
