#pragma once
// Fused clouds of axis-aligned boxes as the Pioneer's sensors see them, for
// the detector's tests: the stereo pair's points where perception::CameraView
// says both cameras see a box face turned toward them (no occlusion between
// boxes: the tests keep them apart), and the level laser's returns (181
// beams over 180 deg at the mount's height), coloured as CloudFusion colours
// them. Names carry a view_ prefix: the test binary is one unity unit.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "perception/camera_view.h"
#include "perception/laser_projection.h"

namespace perception::test {

// The level Pioneer's sensors, as SensorView's defaults have them.
inline const SensorView& view_default() {
  static const SensorView view;
  return view;
}

struct ViewBox {
  Eigen::Vector3d min, max;  // (m)
};

inline ViewBox view_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
  return {centre - size / 2, centre + size / 2};
}

inline void view_add(pcl::PointCloud<pcl::PointXYZRGB>* c, const Eigen::Vector3d& p, bool laser) {
  pcl::PointXYZRGB q;
  q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()), q.z = static_cast<float>(p.z());
  if (laser) {
    q.r = 255, q.g = 96, q.b = 0;
  } else {
    q.r = q.g = q.b = 128;
  }
  c->push_back(q);
}

// The camera's points on `box`: each face on a `step` grid where it faces
// the left camera and lies in the view.
inline void view_camera_points(const ViewBox& box, const CameraView& view, double step,
                               pcl::PointCloud<pcl::PointXYZRGB>* out) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double level = side ? box.max[axis] : box.min[axis];
      const double normal = side ? 1.0 : -1.0;
      if ((view.origin()[axis] - level) * normal <= 0.0) continue;  // turned away
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (double u = box.min[a]; u <= box.max[a] + 1e-9; u += step) {
        for (double v = box.min[b]; v <= box.max[b] + 1e-9; v += step) {
          Eigen::Vector3d p;
          p[axis] = level, p[a] = u, p[b] = v;
          if (view.in_view(p)) view_add(out, p, false);
        }
      }
    }
  }
}

// The level laser's returns on `boxes` (those spanning its plane): the
// nearest hit per beam, `repeats` times (k accumulated scans).
inline void view_laser_points(const std::vector<ViewBox>& boxes, pcl::PointCloud<pcl::PointXYZRGB>* out,
                              int repeats = 1) {
  const Eigen::Vector3d o = LaserMount{}.translation;
  for (int beam = -90; beam <= 90; ++beam) {
    const double yaw = beam * std::numbers::pi / 180.0;
    const Eigen::Vector2d d(std::cos(yaw), std::sin(yaw));
    double best = std::numeric_limits<double>::infinity();
    for (const ViewBox& box : boxes) {
      if (o.z() < box.min.z() || o.z() > box.max.z()) continue;
      double t0 = 0.0, t1 = 8.0;  // the slab test in x and y
      for (int i = 0; i < 2; ++i) {
        if (std::fabs(d[i]) < 1e-12) {
          if (o[i] < box.min[i] || o[i] > box.max[i]) t0 = t1 + 1;
          continue;
        }
        double a = (box.min[i] - o[i]) / d[i], b = (box.max[i] - o[i]) / d[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a), t1 = std::min(t1, b);
      }
      if (t0 <= t1) best = std::min(best, t0);
    }
    if (!std::isfinite(best)) continue;
    for (int r = 0; r < repeats; ++r) view_add(out, Eigen::Vector3d(o.x() + best * d.x(), o.y() + best * d.y(), o.z()), true);
  }
}

// Both sensors' points on `boxes`, the camera's dropped within
// `laser_priority_m` of a laser point (CloudFusion::fuse).
inline pcl::PointCloud<pcl::PointXYZRGB> view_scene(const std::vector<ViewBox>& boxes, const CameraView& view,
                                                    double step = 0.01, double laser_priority_m = 0.05) {
  pcl::PointCloud<pcl::PointXYZRGB> camera, cloud;
  for (const ViewBox& box : boxes) view_camera_points(box, view, step, &camera);
  view_laser_points(boxes, &cloud, 3);
  const std::size_t laser = cloud.size();
  for (const auto& p : camera) {
    bool near = false;
    for (std::size_t i = 0; i < laser && !near; ++i) near = (p.getVector3fMap() - cloud[i].getVector3fMap()).norm() < laser_priority_m;
    if (!near) cloud.push_back(p);
  }
  return cloud;
}

}  // namespace perception::test
