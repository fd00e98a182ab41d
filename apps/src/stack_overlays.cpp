#include "apps/stack_overlays.h"

#include <cmath>

#include "drivers/pose2d.h"

namespace apps {
namespace {

void add_reactive(const stack::ReactiveStack& s, const sim::World& world, render::Overlays* out) {
  const Eigen::Isometry3d base = world.robot_state().pose;
  const perception::VirtualMaps& maps = s.maps();
  const double corridor_top = maps.config().corridor.max_height_m;
  const auto& points = maps.last_points();
  const auto& classes = maps.last_classes();
  for (std::size_t i = 0; i < points.size() && i < classes.size(); ++i) {
    if (classes[i] == perception::PointClass::kMaxRange) continue;
    render::PointClass c = render::PointClass::kObstacle;
    if (classes[i] == perception::PointClass::kFloor) c = render::PointClass::kFloor;
    if (classes[i] == perception::PointClass::kObstacle && points[i].p.z() > corridor_top) c = render::PointClass::kStructure;
    out->laser_points.push_back({base * points[i].p, c});
  }
  const auto map_points = [&base](const perception::VirtualMap& map, const render::Rgba& colour) {
    render::PointSet set;
    set.colour = colour;
    set.size_px = 4.0f;
    for (int b = 0; b < map.size(); ++b) {
      const perception::MapPoint& p = map.at(b);
      if (!p.dummy) set.points.push_back(base * Eigen::Vector3d(p.x_m, p.y_m, p.z_m));
    }
    return set;
  };
  out->point_sets.push_back(map_points(maps.obstacles(), {1.0f, 0.55f, 0.0f, 1.0f}));
  out->point_sets.push_back(map_points(maps.structure(), {0.55f, 0.35f, 1.0f, 1.0f}));
}

void add_viewpoint(const stack::ViewpointStack& s, const sim::Scenario& scenario, render::Overlays* out) {
  // The odometry frame starts at the start pose.
  const Eigen::Isometry3d odom = drivers::to_isometry(scenario.start, scenario.start_floor_z_m);
  const auto in_world = [&odom](const drivers::Pose2D& p, double z) { return odom * Eigen::Vector3d(p.x_m, p.y_m, z); };

  const nav::LocalCostmap& map = s.costmap();
  const auto& cost = map.combined_costs();
  if (std::fabs(scenario.start.yaw_rad) < 1e-9) {
    render::Grid2D grid;
    grid.origin_m = (odom * Eigen::Vector3d(map.origin_x_m(), map.origin_y_m(), 0.0)).head<2>();
    grid.resolution_m = map.resolution_m();
    grid.width = map.size_x();
    grid.height = map.size_y();
    grid.z_m = scenario.start_floor_z_m + 0.01;
    grid.cost.resize(cost.size());
    for (std::size_t i = 0; i < cost.size(); ++i) {
      grid.cost[i] = cost[i] == nav::kCostNoInformation ? NAN : static_cast<float>(cost[i]) / nav::kCostLethal;
    }
    out->grids.push_back(std::move(grid));
  } else {
    // A rotated odometry frame: the cells as points (the grid overlay is world-aligned).
    render::PointSet lethal;
    lethal.colour = {1.0f, 0.0f, 1.0f, 1.0f};
    for (int iy = 0; iy < map.size_y(); ++iy) {
      for (int ix = 0; ix < map.size_x(); ++ix) {
        if (map.combined_cost(ix, iy) != nav::kCostLethal) continue;
        const double x = map.origin_x_m() + (ix + 0.5) * map.resolution_m(), y = map.origin_y_m() + (iy + 0.5) * map.resolution_m();
        lethal.points.push_back(in_world({x, y, 0.0}, 0.01));
      }
    }
    out->point_sets.push_back(std::move(lethal));
  }
  const drivers::Pose2D& at = s.objects_pose();
  Eigen::Isometry3d base_then = odom;
  base_then.translate(Eigen::Vector3d(at.x_m, at.y_m, 0.0));
  base_then.rotate(Eigen::AngleAxisd(at.yaw_rad, Eigen::Vector3d::UnitZ()));
  for (const auto& o : s.objects()) {
    // The box is axis-aligned in base_link; its world box bounds all 8 corners.
    Eigen::AlignedBox3d box;
    for (int c = 0; c < 8; ++c) {
      box.extend(base_then * Eigen::Vector3d((c & 1) ? o.max.x() : o.min.x(), (c & 2) ? o.max.y() : o.min.y(), (c & 4) ? o.max.z() : o.min.z()));
    }
    out->boxes.push_back({box.min(), box.max()});
  }
  if (const auto& g = s.goal()) {
    const Eigen::Vector3d p = in_world(*g, 0.0);
    out->goal = render::GoalPose{p.x(), p.y(), g->yaw_rad + scenario.start.yaw_rad};
  }
  render::Polyline plan;
  plan.colour = {0.0f, 0.9f, 0.3f, 1.0f};
  for (const auto& p : s.planner().global_path()) plan.points.push_back(in_world(p, 0.02));
  if (!plan.points.empty()) out->polylines.push_back(std::move(plan));
}

// A stack in another process: what it reports (rosio's SimNode keeps the
// latest), the obstacle map from base_link, objects and the committed
// target from odom. Its costmap and planned path are not on the wire.
void add_report(const drivers::StackReport& r, const sim::Scenario& scenario, const sim::World& world, render::Overlays* out) {
  const Eigen::Isometry3d base = world.robot_state().pose;
  const Eigen::Isometry3d odom = drivers::to_isometry(scenario.start, scenario.start_floor_z_m);
  render::PointSet obstacles;
  obstacles.colour = {1.0f, 0.55f, 0.0f, 1.0f};
  obstacles.size_px = 4.0f;
  for (const auto& p : r.obstacles) obstacles.points.push_back(base * Eigen::Vector3d(p.x_m, p.y_m, p.z_m));
  if (!obstacles.points.empty()) out->point_sets.push_back(std::move(obstacles));
  render::PointSet objects;
  objects.colour = {0.0f, 0.9f, 0.3f, 1.0f};
  objects.size_px = 8.0f;
  for (const auto& p : r.objects) objects.points.push_back(odom * Eigen::Vector3d(p.x_m, p.y_m, p.z_m));
  if (!objects.points.empty()) out->point_sets.push_back(std::move(objects));
  if (r.target) {
    const Eigen::Vector3d c = odom * Eigen::Vector3d(r.target->x_m, r.target->y_m, r.target->z_m);
    out->boxes.push_back({c - Eigen::Vector3d::Constant(0.05), c + Eigen::Vector3d::Constant(0.05)});
  }
}

}  // namespace

render::Overlays stack_overlays(const AttachedStack& stack, const sim::Scenario& scenario, const sim::World& world,
                                const std::vector<sim::TrajectorySample>& trajectory) {
  render::Overlays out;
  out.polylines.push_back(render::driven_path(trajectory));
  if (stack.reactive) add_reactive(*stack.reactive, world, &out);
  if (stack.viewpoint) add_viewpoint(*stack.viewpoint, scenario, &out);
  if (stack.node) add_report(stack.node->report(), scenario, world, &out);
  return out;
}

}  // namespace apps
