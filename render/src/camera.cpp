#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "drivers/pose2d.h"
#include "sim/tessellation.h"

namespace render {
namespace {

// Optical frame (z forward, x right, y down) in a camera link frame (x
// forward, y left, z up), as sim::StereoCamera mounts it.
Eigen::Matrix3d optical_in_link() {
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  return r;
}

std::string valid_names() {
  std::string out;
  for (const auto& n : camera_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// High to the south-west of the focus, far enough back that its diagonal
// fits the field of view; moved in before a wall that would fill the view.
Eigen::Vector3d focus_eye(const sim::World& world, const Bounds& focus, double hfov_deg) {
  const Eigen::Vector3d centre = (focus.min + focus.max) / 2.0;
  const Eigen::Vector2d extent = (focus.max - focus.min).head<2>();
  const double half_view = 0.5 * extent.norm();
  const double distance = std::max(1.5, 1.1 * half_view / std::tan(hfov_deg * M_PI / 360.0));
  const Eigen::Vector3d target(centre.x(), centre.y(), std::max(focus.min.z(), 0.0));
  const Eigen::Vector3d away = Eigen::Vector3d(-1.0, -1.0, 1.2).normalized();
  Eigen::Vector3d eye = target + distance * away;
  const sim::BulletRayHit hit = world.bullet_ray_test(target + Eigen::Vector3d(0, 0, 0.5), (eye - target).normalized(), distance);
  if (hit.hit) eye = target + Eigen::Vector3d(0, 0, 0.5) + (eye - target).normalized() * std::max(0.5, hit.range_m - 0.15);
  return eye;
}

}  // namespace

Eigen::Isometry3d look_at_pose(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ());
  // Looking straight down or up: no horizon to level with, so x stays world +x.
  right = right.norm() < 1e-9 ? Eigen::Vector3d::UnitX() : right.normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = forward.cross(right);
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

CameraSpec top_view(const Bounds& region, const Bounds& world, double widen) {
  CameraSpec c;
  c.name = "top";
  c.projection = Projection::kOrthographic;
  c.pose.linear() << 1, 0, 0,  //
      0, -1, 0,                //
      0, 0, -1;
  const Eigen::Vector3d centre = (region.min + region.max) / 2.0;
  const Eigen::Vector3d size = region.max - region.min;
  c.pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), std::max(region.max.z(), world.max.z()) + 1.0);
  c.ortho_half_width_m = std::max(0.5 * widen * size.x(), 0.05);
  c.ortho_half_height_m = std::max(0.5 * widen * size.y(), 0.05);
  c.near_m = 0.5;
  c.far_m = c.pose.translation().z() - std::min(region.min.z(), world.min.z()) + 1.0;
  return c;
}

Bounds visual_bounds(const sim::World& world) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : world.visuals()) {
    // Corners of the shape's own bounding box, placed: tight enough for framing.
    const Eigen::Vector3d h = sim::half_extents(*v.geometry);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
      const Eigen::Vector3d p = v.pose * corner;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (!std::isfinite(lo.x())) return {};
  return {lo, hi};
}

const std::vector<std::string>& camera_names() {
  static const std::vector<std::string> names = {"world", "chase", "top", "stereo_left", "stereo_right"};
  return names;
}

CameraSpec resolve_camera(const std::string& name, const sim::World& world, const sim::StereoGeometry& stereo, const Bounds* focus) {
  CameraSpec c;
  c.name = name;
  const bool robot_camera = name == "chase" || name == "stereo_left" || name == "stereo_right";
  if (std::find(camera_names().begin(), camera_names().end(), name) == camera_names().end()) {
    throw std::invalid_argument("unknown camera '" + name + "' (valid: " + valid_names() + ")");
  }
  if (robot_camera && !world.has_robot()) throw std::invalid_argument("camera '" + name + "' needs a robot in the world");
  const Bounds all = visual_bounds(world);
  const Bounds b = focus != nullptr ? *focus : all;
  const Eigen::Vector3d size = b.max - b.min;
  const Eigen::Vector3d centre = (b.min + b.max) / 2.0;
  if (name == "world" && focus != nullptr) {
    c.hfov_deg = 60.0;
    c.pose = look_at_pose(focus_eye(world, b, c.hfov_deg), {centre.x(), centre.y(), std::max(b.min.z(), 0.0)});
    c.far_m = 2.0 * (all.max - all.min).norm() + 1.0;
  } else if (name == "world") {
    // Inside the room (walls would hide it from outside), high in a corner.
    const Eigen::Vector3d eye(b.min.x() + 0.1 * size.x(), b.min.y() + 0.1 * size.y(), std::clamp(0.8 * b.max.z(), 1.0, 3.0));
    c.pose = look_at_pose(eye, {centre.x(), centre.y(), std::max(b.min.z(), 0.0)});
    c.hfov_deg = 75.0;
    c.far_m = 2.0 * size.norm() + 1.0;
  } else if (name == "chase") {
    // Follows the heading only, so a rocking base does not shake the view.
    const Eigen::Isometry3d base = world.robot_state().pose;
    const Eigen::Vector2d heading = drivers::heading(drivers::yaw_of(base));
    const Eigen::Vector3d p = base.translation();
    const Eigen::Vector3d ahead(heading.x(), heading.y(), 0.0);
    Eigen::Vector3d eye = p - 1.6 * ahead + Eigen::Vector3d(0, 0, 1.3);
    // Like a spring arm: a wall between the robot and the camera would fill
    // the view, so the camera moves in to just before it.
    const Eigen::Vector3d pivot = p + Eigen::Vector3d(0, 0, 0.6);
    const Eigen::Vector3d back = eye - pivot;
    const sim::BulletRayHit hit = world.bullet_ray_test(pivot, back.normalized(), back.norm());
    if (hit.hit) eye = pivot + back.normalized() * std::max(0.0, hit.range_m - 0.15);
    c.pose = look_at_pose(eye, p + 1.0 * ahead + Eigen::Vector3d(0, 0, 0.2));
    c.hfov_deg = 65.0;
    c.far_m = 2.0 * size.norm() + 3.0;
  } else if (name == "top") {
    // 2% wider than the region, so its edges are not on the image's.
    c = top_view(b, all, 1.02);
  } else {
    const std::string& link = name == "stereo_left" ? stereo.left_link : stereo.right_link;
    c.pose = world.robot_state().pose * world.robot_link_in_base(link);
    c.pose.linear() = c.pose.linear() * optical_in_link();
    c.hfov_deg = stereo.hfov_deg;
    c.near_m = 0.02;
    c.far_m = 30.0;
    c.show_robot = false;
  }
  return c;
}

}  // namespace render
