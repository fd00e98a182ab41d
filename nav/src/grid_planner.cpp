#include "nav/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace nav {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;

struct OpenNode {
  double f;  // g + h (cells)
  double h;  // heuristic (cells)
  std::int32_t cell;
};

// priority_queue keeps the largest on top: "larger" = worse.
struct Worse {
  bool operator()(const OpenNode& a, const OpenNode& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.cell > b.cell;
  }
};

double octile(int dx, int dy) {
  const int ax = std::abs(dx);
  const int ay = std::abs(dy);
  return static_cast<double>(std::max(ax, ay) - std::min(ax, ay)) + kSqrt2 * static_cast<double>(std::min(ax, ay));
}

bool cell_free(const LocalCostmap& costmap, double x, double y) {
  int ix = 0;
  int iy = 0;
  return costmap.world_to_cell(x, y, &ix, &iy) && costmap.combined_cost(ix, iy) < kCostInscribed;
}

// Turns `from` to face `to` (unchanged where they coincide).
void face(drivers::Pose2D* from, const drivers::Pose2D& to) {
  if (to.x_m != from->x_m || to.y_m != from->y_m) from->yaw_rad = std::atan2(to.y_m - from->y_m, to.x_m - from->x_m);
}

}  // namespace

GridPlannerConfig load_grid_planner_config(const config::YamlNode& node) {
  node.allow_only({"inflation_cost_weight", "clearance_cost_weight", "clearance_margin", "escape_cost_factor"});
  GridPlannerConfig c;
  c.inflation_cost_weight = node.number_or("inflation_cost_weight", c.inflation_cost_weight, 0.0, 100.0, "");
  c.clearance_cost_weight = node.number_or("clearance_cost_weight", c.clearance_cost_weight, 0.0, 100.0, "");
  c.clearance_margin_m = node.number_or("clearance_margin", c.clearance_margin_m, 0.0, 5.0, "m");
  c.escape_cost_factor = node.number_or("escape_cost_factor", c.escape_cost_factor, 1.0, 1000.0, "");
  return c;
}

bool clamp_goal_to_window(const LocalCostmap& costmap, const drivers::Pose2D& start, const drivers::Pose2D& goal,
                          drivers::Pose2D* clamped) {
  const double res = costmap.resolution_m();
  const double x0 = costmap.origin_x_m() + res;
  const double x1 = costmap.origin_x_m() + costmap.size_x() * res - res;
  const double y0 = costmap.origin_y_m() + res;
  const double y1 = costmap.origin_y_m() + costmap.size_y() * res - res;
  *clamped = goal;
  if (goal.x_m >= x0 && goal.x_m <= x1 && goal.y_m >= y0 && goal.y_m <= y1) return true;
  // The last point of start -> goal inside the shrunk window. A start outside
  // it (the window was not re-centred) clamps the goal per coordinate.
  double px = std::clamp(goal.x_m, x0, x1);
  double py = std::clamp(goal.y_m, y0, y1);
  if (start.x_m >= x0 && start.x_m <= x1 && start.y_m >= y0 && start.y_m <= y1) {
    const double dx = goal.x_m - start.x_m;
    const double dy = goal.y_m - start.y_m;
    double t = 1.0;
    if (dx > 0.0) t = std::min(t, (x1 - start.x_m) / dx);
    if (dx < 0.0) t = std::min(t, (x0 - start.x_m) / dx);
    if (dy > 0.0) t = std::min(t, (y1 - start.y_m) / dy);
    if (dy < 0.0) t = std::min(t, (y0 - start.y_m) / dy);
    px = start.x_m + t * dx;
    py = start.y_m + t * dy;
  }
  // Back along the line to the first free cell, in half-cell steps.
  const double bx = start.x_m - px;
  const double by = start.y_m - py;
  const double len = std::hypot(bx, by);
  const double step = 0.5 * res;
  int sx = 0;
  int sy = 0;
  const bool start_inside = costmap.world_to_cell(start.x_m, start.y_m, &sx, &sy);
  for (double s = 0.0; s < len; s += step) {
    const double qx = px + bx * (s / len);
    const double qy = py + by * (s / len);
    int ix = 0;
    int iy = 0;
    if (start_inside && costmap.world_to_cell(qx, qy, &ix, &iy) && ix == sx && iy == sy) break;
    if (cell_free(costmap, qx, qy)) {
      clamped->x_m = qx;
      clamped->y_m = qy;
      return true;
    }
  }
  return false;
}

GridPlanner::GridPlanner(GridPlannerConfig config) : config_(config) {}

std::vector<drivers::Pose2D> GridPlanner::plan(const LocalCostmap& costmap, const drivers::Pose2D& start,
                                               const drivers::Pose2D& goal) {
  last_goal_clamped_ = false;
  last_expanded_ = 0;
  int sx = 0;
  int sy = 0;
  if (!costmap.world_to_cell(start.x_m, start.y_m, &sx, &sy)) return {};
  drivers::Pose2D target;
  if (!clamp_goal_to_window(costmap, start, goal, &target)) return {};
  last_goal_clamped_ = target.x_m != goal.x_m || target.y_m != goal.y_m;
  int gx = 0;
  int gy = 0;
  if (!costmap.world_to_cell(target.x_m, target.y_m, &gx, &gy)) return {};

  const std::vector<std::uint8_t>& cost = costmap.combined_costs();
  const auto start_cell = static_cast<std::int32_t>(costmap.index(sx, sy));
  const auto goal_cell = static_cast<std::int32_t>(costmap.index(gx, gy));
  if (start_cell == goal_cell) {
    drivers::Pose2D s = start;
    face(&s, target);
    return {s, target};
  }
  if (cost[goal_cell] >= kCostInscribed) return {};

  fill_step_factors(costmap);
  if (!search(costmap, sx, sy, gx, gy)) return {};
  return trace_path(costmap, start, target, goal_cell);
}

void GridPlanner::fill_step_factors(const LocalCostmap& costmap) {
  const std::vector<std::uint8_t>& cost = costmap.combined_costs();
  const int nx = costmap.size_x();
  const int ny = costmap.size_y();
  const double w = config_.inflation_cost_weight;
  const double escape = (1.0 + w + config_.clearance_cost_weight) * config_.escape_cost_factor;
  step_factor_.resize(cost.size());
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const std::size_t i = costmap.index(x, y);
      if (cost[i] >= kCostInscribed) {
        step_factor_[i] = escape;
        continue;
      }
      double clearance = 0.0;
      for (std::size_t l = 0; l < costmap.layer_count(); ++l) {
        const double ins = costmap.inscribed_radius_m(l);
        const double circ = costmap.circumscribed_radius_m(l) + config_.clearance_margin_m;
        if (circ <= ins) continue;
        clearance = std::max(clearance, std::clamp((circ - costmap.obstacle_distance_m(l, x, y)) / (circ - ins), 0.0, 1.0));
      }
      step_factor_[i] = 1.0 + w * static_cast<double>(cost[i]) / 252.0 + config_.clearance_cost_weight * clearance;
    }
  }
}

bool GridPlanner::search(const LocalCostmap& costmap, int sx, int sy, int gx, int gy) {
  const std::vector<std::uint8_t>& cost = costmap.combined_costs();
  const int nx = costmap.size_x();
  const int ny = costmap.size_y();
  const auto start_cell = static_cast<std::int32_t>(costmap.index(sx, sy));
  const auto goal_cell = static_cast<std::int32_t>(costmap.index(gx, gy));
  const std::size_t cells = cost.size();
  g_.assign(cells, std::numeric_limits<double>::infinity());
  parent_.assign(cells, -1);
  closed_.assign(cells, 0);
  std::priority_queue<OpenNode, std::vector<OpenNode>, Worse> open;
  g_[start_cell] = 0.0;
  open.push({octile(gx - sx, gy - sy), octile(gx - sx, gy - sy), start_cell});

  // Fixed neighbour order: E, W, N, S, NE, NW, SE, SW.
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
  while (!open.empty()) {
    const OpenNode node = open.top();
    open.pop();
    if (closed_[node.cell] != 0) continue;
    closed_[node.cell] = 1;
    ++last_expanded_;
    if (node.cell == goal_cell) break;
    const int ax = node.cell % nx;
    const int ay = node.cell / nx;
    const bool from_free = cost[node.cell] < kCostInscribed;
    // A move into b is allowed when b is not lethal and either free or we
    // are still escaping from a blocked start.
    auto passable = [&](int x, int y) {
      const std::uint8_t c = cost[costmap.index(x, y)];
      return c != kCostLethal && (c < kCostInscribed || !from_free);
    };
    for (int k = 0; k < 8; ++k) {
      const int bx = ax + kDx[k];
      const int by = ay + kDy[k];
      if (bx < 0 || by < 0 || bx >= nx || by >= ny || !passable(bx, by)) continue;
      const bool diagonal = k >= 4;
      // No corner cutting past a cell we could not enter.
      if (diagonal && (!passable(ax + kDx[k], ay) || !passable(ax, ay + kDy[k]))) continue;
      const auto b = static_cast<std::int32_t>(costmap.index(bx, by));
      if (closed_[b] != 0) continue;
      const double ng = g_[node.cell] + (diagonal ? kSqrt2 : 1.0) * step_factor_[b];
      if (ng < g_[b]) {
        g_[b] = ng;
        parent_[b] = node.cell;
        const double h = octile(gx - bx, gy - by);
        open.push({ng + h, h, b});
      }
    }
  }
  return closed_[goal_cell] != 0;
}

std::vector<drivers::Pose2D> GridPlanner::trace_path(const LocalCostmap& costmap, const drivers::Pose2D& start,
                                                     const drivers::Pose2D& target, std::int32_t goal_cell) const {
  const int nx = costmap.size_x();
  std::vector<std::int32_t> chain;
  for (std::int32_t c = goal_cell; c != -1; c = parent_[c]) chain.push_back(c);
  std::reverse(chain.begin(), chain.end());
  std::vector<drivers::Pose2D> path;
  path.reserve(chain.size());
  path.push_back(start);
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
    const Eigen::Vector2d c = costmap.cell_center(chain[i] % nx, chain[i] / nx);
    path.push_back({c.x(), c.y(), 0.0});
  }
  path.push_back(target);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) face(&path[i], path[i + 1]);
  return path;
}

}  // namespace nav
