#include "apps/framing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/assertion_kinds.h"

namespace apps {
namespace {

void extend_by_figure(const sim::AssertionFigure& f, const sim::World& world, Eigen::AlignedBox3d* box) {
  for (const auto& region : f.regions) {
    for (const auto& p : region) box->extend(Eigen::Vector3d(p.x(), p.y(), 0.0));
  }
  for (const auto& s : f.segments) {
    for (const auto& p : s) box->extend(Eigen::Vector3d(p.x(), p.y(), 0.0));
  }
  for (const auto& c : f.circles) {
    box->extend(Eigen::Vector3d(c.centre.x() - c.radius_m, c.centre.y() - c.radius_m, 0.0));
    box->extend(Eigen::Vector3d(c.centre.x() + c.radius_m, c.centre.y() + c.radius_m, 0.0));
  }
  for (const auto& b : f.bodies) {
    // A body named that the world has not (a removed one) frames nothing.
    try {
      box->extend(world.body_bounds(b));
    } catch (const std::invalid_argument&) {
    }
  }
}

render::Polyline red_line(std::vector<Eigen::Vector3d> points) {
  render::Polyline p;
  p.points = std::move(points);
  p.colour = {1.0f, 0.1f, 0.1f, 1.0f};
  p.width_px = 3.0f;
  return p;
}

}  // namespace

render::Bounds run_focus(const sim::Scenario& scenario, const sim::World& world, const std::vector<sim::TrajectorySample>& trajectory,
                         const sim::AssertionFigure* failed) {
  Eigen::AlignedBox3d box;
  box.extend(Eigen::Vector3d(scenario.start.x_m, scenario.start.y_m, scenario.start_floor_z_m));
  for (const auto& s : trajectory) box.extend(s.robot.pose.translation());
  if (world.has_robot()) box.extend(world.body_bounds(world.robot_body_name()));
  for (const auto& a : scenario.assertions) extend_by_figure(sim::assertion_figure(a), world, &box);
  if (failed != nullptr) extend_by_figure(*failed, world, &box);
  const Eigen::Vector3d margin(kFocusMarginM, kFocusMarginM, 0.0);
  Eigen::Vector3d lo = box.min() - margin, hi = box.max() + margin;
  for (int i = 0; i < 2; ++i) {
    const double grow = std::max(0.0, kMinFocusM - (hi[i] - lo[i])) / 2.0;
    lo[i] -= grow, hi[i] += grow;
  }
  // The world's height, so the cameras clear what stands in the focus.
  const render::Bounds all = render::visual_bounds(world);
  lo.z() = std::min(lo.z(), all.min.z());
  hi.z() = std::max(hi.z(), all.max.z());
  // Nothing beyond the world's own bounds: a margin past a wall shows only the void.
  for (int i = 0; i < 2; ++i) {
    if (all.max[i] <= all.min[i]) continue;
    lo[i] = std::max(lo[i], all.min[i]);
    hi[i] = std::min(hi[i], all.max[i]);
  }
  return {lo, hi};
}

void add_figure_overlays(const sim::AssertionFigure& figure, const sim::World& world, double floor_z_m, render::Overlays* out) {
  const double z = floor_z_m + 0.03;
  for (const auto& region : figure.regions) {
    std::vector<Eigen::Vector3d> ring;
    for (const auto& p : region) ring.emplace_back(p.x(), p.y(), z);
    if (!ring.empty()) ring.push_back(ring.front());
    out->polylines.push_back(red_line(std::move(ring)));
  }
  for (const auto& s : figure.segments) out->polylines.push_back(red_line({{s[0].x(), s[0].y(), z}, {s[1].x(), s[1].y(), z}}));
  for (const auto& c : figure.circles) {
    std::vector<Eigen::Vector3d> ring;
    constexpr int kSegments = 48;
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kSegments;
      ring.emplace_back(c.centre.x() + c.radius_m * std::cos(a), c.centre.y() + c.radius_m * std::sin(a), z);
    }
    out->polylines.push_back(red_line(std::move(ring)));
    if (c.yaw_rad) {
      const Eigen::Vector3d o(c.centre.x(), c.centre.y(), z);
      const Eigen::Vector3d tip = o + std::max(0.3, c.radius_m) * Eigen::Vector3d(std::cos(*c.yaw_rad), std::sin(*c.yaw_rad), 0.0);
      out->polylines.push_back(red_line({o, tip}));
    }
  }
  for (const auto& b : figure.bodies) {
    Eigen::AlignedBox3d box;
    try {
      box = world.body_bounds(b);
    } catch (const std::invalid_argument&) {
      continue;
    }
    out->boxes.push_back({box.min(), box.max(), {1.0f, 0.1f, 0.1f, 1.0f}});
  }
}

void add_scale_bar(const render::CameraSpec& top, double floor_z_m, render::Overlays* out) {
  const double z = floor_z_m + 0.04;
  // The lower left corner of what the view must show (north up: -x, -y).
  const Eigen::Vector3d centre = top.pose.translation();
  const Eigen::Vector3d start(centre.x() - top.ortho_half_width_m + 0.2, centre.y() - top.ortho_half_height_m + 0.2, z);
  render::Polyline black, white;
  black.points = {start, start + Eigen::Vector3d(0.5, 0, 0)};
  black.colour = {0.0f, 0.0f, 0.0f, 1.0f};
  white.points = {start + Eigen::Vector3d(0.5, 0, 0), start + Eigen::Vector3d(1.0, 0, 0)};
  white.colour = {1.0f, 1.0f, 1.0f, 1.0f};
  black.width_px = white.width_px = 6.0f;
  out->polylines.push_back(black);
  out->polylines.push_back(white);
}

}  // namespace apps
