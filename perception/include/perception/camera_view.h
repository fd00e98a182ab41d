#pragma once
// What the sensors can see from where they sit on the robot: the view volume
// of the stereo pair and the plane of the level laser, in base_link. The
// object detector uses it to tell an object's end from the end of the view
// (issue 13, "geometry from visible fragments"; paper 2, section 3.3 detects
// on the fused cloud without it).
//
// The stereo pair's view is where both cameras see a point (the block
// matcher needs it in both images) and its depth along the optical axis lies
// within the fusion's near/far cut (FusionConfig::near_cut_m, far_cut_m):
// the intersection of the left and right frusta, ten half-spaces through the
// optical centres and at the cuts. For the level Pioneer pair (0.522 m up,
// +-10 deg horizontally, +-7.5 deg vertically) that is, at planar distance d
// ahead of the camera: heights 0.522 - 0.132 d to 0.522 + 0.132 d (so no
// floor nearer than 3.9 m), and a width of 2 (0.176 d - 0.06) m, centred
// between the cameras.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "drivers/stereo_frame.h"
#include "perception/cloud_fusion.h"
#include "perception/laser_projection.h"

namespace perception {

// The heights a sensor sees at one (x, y): [min_z, max_z] (m).
struct HeightRange {
  double min_z_m = 0.0;  // lowest visible height (m)
  double max_z_m = 0.0;  // highest (m)
};

// The stereo pair's view volume in base_link. Immutable; cheap to copy.
class CameraView {
 public:
  // The Pioneer's pair (CameraMount's defaults) with the fusion's default cuts.
  CameraView();
  // The left camera's optical frame (z forward, x right, y down) in
  // base_link; the right camera `baseline_m` along its +x with the same
  // orientation (0: one camera); a point's image coordinates x/z in
  // [tan_x_min, tan_x_max] and y/z in [tan_y_min, tan_y_max] (x/z is the
  // tangent of the ray's angle from the axis); its depth z in [near_m, far_m].
  // @throws std::invalid_argument unless tan_*_min < tan_*_max, 0 <= near_m < far_m, baseline_m >= 0.
  CameraView(const Eigen::Isometry3d& optical_in_base, double baseline_m, double tan_x_min, double tan_x_max,
             double tan_y_min, double tan_y_max, double near_m, double far_m);

  // From the mount's fields of view (symmetric about the optical axis).
  static CameraView from_mount(const CameraMount& mount, double near_m, double far_m);
  // From a frame's intrinsics: the outermost pixel centres bound the view
  // (the rays that gave points), the frame's baseline; the mount's pose.
  // @throws std::invalid_argument for a frame without intrinsics (fx, fy <= 0 or an empty image).
  static CameraView from_frame(const CameraMount& mount, const drivers::StereoFrame& frame, double near_m, double far_m);

  // Whether both cameras see the base_link point within the cuts.
  bool in_view(const Eigen::Vector3d& p) const;
  // The heights seen above base_link's (x, y); none when no height is (the
  // point is outside the horizontal field of view or the cuts there).
  std::optional<HeightRange> visible_heights(double x, double y) const;
  std::optional<double> lowest_visible_z(double x, double y) const;   // visible_heights' min_z (m)
  std::optional<double> highest_visible_z(double x, double y) const;  // its max_z (m)
  // Signed distance from `p` to the nearest side (left or right) edge of
  // the view: positive inside, negative beyond it (m). The top and bottom
  // edges and the cuts do not count.
  double side_margin_m(const Eigen::Vector3d& p) const;
  // The left optical centre in base_link (m).
  const Eigen::Vector3d& origin() const { return origin_; }

 private:
  // n . p + d >= 0 with |n| = 1, p in base_link (m).
  struct HalfSpace {
    Eigen::Vector3d n;
    double d;
    bool side;  // a left or right edge of an image
  };
  std::vector<HalfSpace> planes_;
  Eigen::Vector3d origin_;
};

// All the detector needs to know of the sensors (object_detector.h).
struct SensorView {
  CameraView camera;
  // Height of the level laser's plane in base_link (m); none: no laser, or
  // one that is not held level (a nodding scan's points measure heights).
  std::optional<double> laser_plane_z_m = LaserMount{}.translation.z();
  // The fusion drops stereo points this close to a laser point
  // (FusionConfig::laser_priority_radius_m): on an object the laser hits, the
  // camera's points start this far above the laser's plane (m).
  double laser_priority_radius_m = FusionConfig{}.laser_priority_radius_m;
  // The laser's position in base_link's x, y: where its beams start (m).
  Eigen::Vector2d laser_origin_m = LaserMount{}.translation.head<2>();
};

// The robot's sensors as the viewpoint stack has them configured: the
// camera's view from the mount (or, more exactly, from a frame's
// intrinsics), the fusion's near/far cut, and the laser's mount height (the
// viewpoint stack holds the scanner level), the fusion's laser priority.
SensorView sensor_view(const CameraMount& camera, const FusionConfig& fusion, const LaserMount& laser);
SensorView sensor_view(const CameraMount& camera, const drivers::StereoFrame& frame, const FusionConfig& fusion,
                       const LaserMount& laser);

}  // namespace perception
