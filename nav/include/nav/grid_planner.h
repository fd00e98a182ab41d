#pragma once
// Global path on the local costmap: A* over the cells, 8-connected, for the
// path the DWA local planner follows (second paper, section 5, Algorithm 3:
// "proximity to ... global path"; ROS nav_core's global planner role).
//
// Robot model: per layer, the circle inscribed in that layer's footprint.
// A cell is blocked when the circle of some layer, centred there, overlaps a
// lethal cell of that layer, i.e. the layer's inflated cost is >= 253
// (kCostInscribed); the combined cost (maximum over layers) says exactly
// that. The inscribed circle is optimistic for the full footprint: the DWA
// checks the real polygons along its trajectories.
//
// Step cost: the step's length in cells, times
//   1 + inflation_cost_weight * cost / 252
//     + clearance_cost_weight * max over layers of
//         clamp((circumscribed + clearance_margin - d)
//               / (circumscribed + clearance_margin - inscribed), 0, 1)
// with cost the combined inflation cost of the cell entered (the decaying
// band of Table 1's inflation) and d its distance to the layer's nearest
// obstacle. The second term is an addition to costmap_2d: the inflation band
// of Table 1 ends at 0.24 m, short of the base's circumscribed radius
// (0.30 m), so without it paths hug obstacles where the rectangular robot
// can no longer turn, and the DWA, whose arcs are at least min_vel_x *
// sim_time long, gets boxed in at corners; the margin leaves room for the
// DWA's tracking error. Heuristic: the octile distance
// (admissible: no step costs less than its length). Ties on f are broken by
// the smaller heuristic, then by the smaller cell index: deterministic.
//
// The robot may start inside the blocked band (the inscribed circle is only
// an approximation, or an obstacle appeared): from a blocked, non-lethal
// start it may move through blocked non-lethal cells, at escape_cost_factor
// times the cost, until it reaches a free cell; a free cell never leads back
// into the band.
//
// A goal outside the window is clamped toward the window: it is moved along
// the straight line from the start to the last point of that line inside the
// window shrunk by one cell; if that point's cell is blocked, it is moved
// back along the line (toward the start) to the first free cell. A goal
// inside the window is never moved: if its cell is blocked, there is no path.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/pose2d.h"
#include "nav/local_costmap.h"

namespace nav {

struct GridPlannerConfig {
  double inflation_cost_weight = 3.0;  // extra step cost at inflation cost 252, relative to a free step (1)
  double clearance_cost_weight = 2.0;  // extra step cost at the inscribed distance, 0 beyond the margin (1)
  double clearance_margin_m = 0.1;     // the clearance cost reaches this far beyond the circumscribed radius (m)
  double escape_cost_factor = 10.0;    // step-cost multiplier inside the blocked band when starting in it (1)
};

// Reads a `grid_planner:` mapping (keys as the fields); every field optional.
GridPlannerConfig load_grid_planner_config(const config::YamlNode& node);

// The goal the planner aims for: `goal` itself when inside the window (one
// cell in from the edge), else the clamped point described above (the goal's
// yaw kept). Returns false when no free cell lies on the line.
bool clamp_goal_to_window(const LocalCostmap& costmap, const drivers::Pose2D& start, const drivers::Pose2D& goal,
                          drivers::Pose2D* clamped);

class GridPlanner {
 public:
  explicit GridPlanner(GridPlannerConfig config = {});

  // Path from `start` to `goal` (odom frame): the exact start, the centres
  // of the cells in between, the exact (possibly clamped) goal with its yaw;
  // every other pose faces the next one. Empty when the start is outside
  // the window, the (clamped) goal's cell is blocked or nothing connects
  // them.
  std::vector<drivers::Pose2D> plan(const LocalCostmap& costmap, const drivers::Pose2D& start,
                                    const drivers::Pose2D& goal);

  bool last_goal_clamped() const { return last_goal_clamped_; }  // of the last plan()
  std::size_t last_expanded() const { return last_expanded_; }   // cells expanded by the last plan()
  const GridPlannerConfig& config() const { return config_; }

 private:
  void fill_step_factors(const LocalCostmap& costmap);                // step_factor_ per cell
  bool search(const LocalCostmap& costmap, int sx, int sy, int gx, int gy);  // A*: reached the goal?
  // The found cells as poses, from the exact start to the exact target.
  std::vector<drivers::Pose2D> trace_path(const LocalCostmap& costmap, const drivers::Pose2D& start,
                                          const drivers::Pose2D& target, std::int32_t goal_cell) const;

  GridPlannerConfig config_;
  bool last_goal_clamped_ = false;
  std::size_t last_expanded_ = 0;
  // Scratch, reused between calls.
  std::vector<double> g_;
  std::vector<double> step_factor_;  // per cell, for the cost above
  std::vector<std::int32_t> parent_;
  std::vector<std::uint8_t> closed_;
};

}  // namespace nav
