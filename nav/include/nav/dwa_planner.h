#pragma once
// Dynamic Window local planner: Algorithm 3 of the second paper ("A
// Viewpoint Planning and Navigation Algorithm for Mobile Robots using Depth
// Images", section 5; Fox, Burgard & Thrun 1997), with ROS nav_core /
// base_local_planner's parameters (Table 2) and behaviour, for the
// differential-drive Pioneer 3-DX (Table 2's holonomic y is ignored).
//
// Each compute() call (one controller period):
// 1. Goal: within xy_goal_tolerance the position is latched (the robot no
//    longer translates for this goal) and the robot rotates in place to the
//    goal yaw (the short way round, or the long way when the short one
//    collides); within yaw_goal_tolerance it stops: kReached.
// 2. Global path: A* on the costmap (GridPlanner) from the robot to the goal,
//    re-planned every replan_period (0: every call) and at once when the goal
//    changes. No path: stop, kUnreachable (section 5: "If the goal is
//    unreachable ... the planner fails and the robot stops").
// 3. Turning: when the path, path_lookahead ahead, lies more than
//    rotate_to_path_threshold off the heading, rotate in place toward it
//    (until within rotate_to_path_done: hysteresis).
// 4. Otherwise Algorithm 3: sample vx_samples x vth_samples velocities in the
//    dynamic window (line 2; v in [min_vel_x, max_vel_x], w in
//    [-max_rotational_vel, max_rotational_vel], both within one controller
//    period's acceleration of the current velocity; the w sample nearest to 0
//    is snapped to exactly 0 so that "straight" is always a candidate),
//    forward-simulate each for sim_time at sim_granularity with constant
//    (v, w) (line 4), discard a trajectory whose footprint collides at any
//    step (lines 5-6, LocalCostmap::footprint_in_collision), score the rest
//    (line 8, lower is better, as base_local_planner's TrajectoryPlanner):
//      path_distance_bias * path_dist + goal_distance_bias * goal_dist
//      + occdist_scale * occ + speed_bias * (1 - v / max_vel_x)
//    with
//    - path_dist: the distance (cells) to the nearest point of the global
//      path, the largest of those taken every ~0.2 s along the trajectory
//      and at its end (base_local_planner takes the end only; with it, arcs
//      cut the corners the path goes around and the rectangular robot gets
//      boxed in at them);
//    - goal_dist: the path's remaining length (cells) from the point nearest
//      to the trajectory's end (along the path, not base_local_planner's
//      obstacle-aware flood fill; the nearest point is searched only on the
//      stretch the trajectories can reach, so a path folding back behind a
//      wall is never "near");
//    - occ: the highest combined costmap cost (0..253) under the
//      trajectory's poses;
//    and pick the lowest (line 9; ties: the first sample, v from high to
//    low, w from low to high). A trajectory whose footprint, grown by
//    footprint_padding, touches a lethal cell is admissible but ranks after
//    every one that keeps the margin: cells flicker by one as the cloud and
//    the odometry move, and a margin of one cell keeps the robot off them.
// 5. Nothing admissible: turn in place (by at least
//    rotate_to_path_threshold) toward the path's side, else the other way,
//    else by half and a quarter of that angle, or brake when all collide.
//    After unreachable_timeout without progress: kUnreachable. Progress is an
//    admissible sampled trajectory, a turn to the goal heading, or a turn
//    toward the path while the sampled arcs are not blocked; turns made while
//    they are blocked (step 5, and step 3 right after it) do not count, so a
//    boxed-in robot does not turn back and forth forever.
//
// Every command, stops included, stays within one controller period's
// acceleration (acc_lim_x, acc_lim_th) of the given current velocity: unlike
// base_local_planner's rotateToGoal, the acceleration limit wins over
// min_in_place_rotational_vel when starting to turn from rest (0.32 rad/s in
// the first period with the defaults, then at least 0.4 rad/s), and a stop
// from a high turn rate takes more than one period. In-place rotations are
// only commanded when the commanded motion over one controller period and
// the footprint swept up to the target heading (or sim_time) are
// collision-free.
#include <cstddef>
#include <string_view>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "drivers/velocity_command.h"
#include "nav/grid_planner.h"
#include "nav/local_costmap.h"

namespace nav {

struct DwaConfig {
  // Table 2.
  double max_vel_x_mps = 0.2;                     // fastest forward speed (m/s)
  double min_vel_x_mps = 0.1;                     // slowest forward speed when translating (m/s)
  double max_rotational_vel_radps = 1.0;          // fastest turn rate (rad/s)
  double min_in_place_rotational_vel_radps = 0.4; // slowest in-place turn rate (rad/s)
  double acc_lim_x_mps2 = 2.5;                    // forward acceleration limit (m/s^2)
  double acc_lim_th_radps2 = 3.2;                 // rotational acceleration limit (rad/s^2)
  // Dynamic window and forward simulation (dwa_local_planner defaults).
  double controller_period_s = 0.1;  // the caller's compute() period: the window spans one period (s)
  double sim_time_s = 1.7;           // forward-simulation horizon (s)
  double sim_granularity_s = 0.05;   // forward-simulation step, also the collision-check step (s)
  int vx_samples = 20;               // forward-speed samples (samples)
  int vth_samples = 20;              // turn-rate samples (samples)
  // Scoring (base_local_planner TrajectoryPlanner defaults; distances in cells).
  double path_distance_bias = 0.6;  // weight of the distance to the global path (1/cell)
  double goal_distance_bias = 0.8;  // weight of the remaining path length (1/cell)
  double occdist_scale = 0.01;      // weight of the highest cost under the trajectory (1/cost)
  double speed_bias = 1.0;          // weight of the missing speed, (1 - v / max_vel_x) (cells)
  double footprint_padding_m = 0.05;  // preferred clearance: closer trajectories only when nothing else is admissible (m)
  // Goal.
  double xy_goal_tolerance_m = 0.10;     // position tolerance at the goal (m)
  double yaw_goal_tolerance_rad = 0.2;   // heading tolerance at the goal (rad)
  // Turning in place toward the path.
  double path_lookahead_m = 0.4;                // the path point that sets the heading to turn to (m)
  double rotate_to_path_threshold_rad = 1.0;    // start turning in place above this heading error (rad)
  double rotate_to_path_done_rad = 0.3;         // ... and stop turning below this one (rad)
  // Global path and failure.
  double replan_period_s = 0.2;        // re-plan at most this often; 0 = every call (s)
  double unreachable_timeout_s = 3.0;  // no admissible motion this long: kUnreachable (s)
  GridPlannerConfig planner;           // the global path's A*
};

// Reads a `dwa:` mapping; every field optional, unknown keys and values out
// of range rejected with file:line. Keys are the field names without the unit
// suffix (max_vel_x, acc_lim_th, sim_time, ...; `planner:` is a
// grid_planner mapping).
DwaConfig load_dwa_config(const config::YamlNode& node);

struct DwaResult {
  enum class Status { kDriving, kReached, kUnreachable };
  drivers::VelocityCommand command;  // stamped `now`, base_link
  Status status = Status::kDriving;
  std::size_t admissible = 0;  // trajectories that passed the collision check
  std::size_t sampled = 0;     // trajectories simulated (in-place rotations included)
};

std::string_view dwa_status_name(DwaResult::Status status);

class DwaPlanner {
 public:
  explicit DwaPlanner(DwaConfig config = {});  // throws std::invalid_argument on an inconsistent config

  // One controller period: `pose` is the odometry pose (odom frame), v and w
  // the current forward speed (m/s) and turn rate (rad/s), `goal` in odom.
  // Deterministic: the same calls give the same commands.
  DwaResult compute(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                    const drivers::Pose2D& goal, drivers::TimeNs now);

  void reset();  // forgets the path, the latches and the timers

  // For rendering and logs.
  const std::vector<drivers::Pose2D>& global_path() const { return path_; }
  const std::vector<drivers::Pose2D>& best_trajectory() const { return best_trajectory_; }
  const DwaConfig& config() const { return config_; }

 private:
  void replan(const LocalCostmap& costmap, const drivers::Pose2D& pose, const drivers::Pose2D& goal,
              drivers::TimeNs now);
  void advance_robot_index(const drivers::Pose2D& pose);
  double heading_error_to_path(const drivers::Pose2D& pose) const;
  // An in-place rotation by `angle` (rad): the command, and whether its swept
  // footprint is free.
  bool rotate_command(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w, double angle,
                      drivers::VelocityCommand* command);
  void brake(double v, double w, drivers::VelocityCommand* command) const;
  bool timed_out(drivers::TimeNs now) const;  // no admissible motion for unreachable_timeout
  void track_goal(const drivers::Pose2D& goal, drivers::TimeNs now);  // a new goal resets
  // The steps of compute(), numbered as in the header comment.
  void turn_to_goal_heading(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                            const drivers::Pose2D& goal, drivers::TimeNs now, DwaResult* result);  // 1
  bool rotate_to_path(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                      double heading_error, drivers::TimeNs now, DwaResult* result);  // 3: true if decided
  bool sample_arcs(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w, drivers::TimeNs now,
                   DwaResult* result);  // 4: true if an arc is admissible
  void escape_in_place(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                       double heading_error, drivers::TimeNs now, DwaResult* result);  // 5
  // Step 4's parts.
  struct ArcSampling {
    int steps = 1;                  // simulation steps per arc
    double h = 0.0;                 // their length (s)
    int stride = 1;                 // steps between path-distance checks
    std::size_t last_segment = 0;   // the path stretch an arc may end near ends here
  };
  struct ArcOutcome {
    std::uint8_t occ = 0;    // highest combined cost under the arc
    bool tight = false;      // closer than footprint_padding somewhere
    double path_dist = 0.0;  // largest distance from the path stretch (m)
    double along = 0.0;      // arc length of the path point nearest the end (m)
  };
  std::vector<double> angular_samples(double w) const;
  void project_on_path(std::size_t last_segment, double x, double y, double* dist, double* along) const;
  bool simulate_arc(const LocalCostmap& costmap, const drivers::Pose2D& pose, double vs, double wsamp,
                    const ArcSampling& sampling, ArcOutcome* out) const;
  void keep_best_arc(const drivers::Pose2D& pose, double best_v, double best_w, const ArcSampling& sampling);

  DwaConfig config_;
  GridPlanner planner_;
  std::vector<drivers::Pose2D> path_;  // global path (odom)
  std::vector<double> path_s_;         // arc length at each path pose (m)
  std::size_t robot_index_ = 0;        // path pose nearest to the robot
  bool have_goal_ = false;
  drivers::Pose2D goal_;
  bool have_plan_time_ = false;
  drivers::TimeNs plan_time_ = 0;
  bool xy_latched_ = false;
  bool rotating_to_path_ = false;
  bool forward_blocked_ = false;       // the last sampling found nothing admissible
  drivers::TimeNs last_admissible_ = 0;  // last progress: see unreachable_timeout
  std::vector<drivers::Pose2D> best_trajectory_;
  std::vector<drivers::Pose2D> trajectory_;  // scratch
};

}  // namespace nav
