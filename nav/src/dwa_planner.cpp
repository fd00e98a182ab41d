#include "nav/dwa_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "drivers/pose2d.h"

namespace nav {
namespace {

double move_toward(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

double sign_of(double x) { return x < 0.0 ? -1.0 : 1.0; }

// Added to the score of a trajectory that passes closer than the padding:
// such trajectories are only taken when no other is admissible.
constexpr double kTightPenalty = 1e6;

// The window [lo, hi] of a velocity within reach of `now` in one period; when
// the limits cannot be met within one period (a speed beyond them, or a
// minimum beyond the acceleration), the reachable speed nearest to them.
void dynamic_window(double now, double min_v, double max_v, double step, double* lo, double* hi) {
  *lo = std::max(min_v, now - step);
  *hi = std::min(max_v, now + step);
  if (*lo > *hi) *lo = *hi = now < min_v ? now + step : now - step;
}

void validate(const DwaConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("DwaPlanner: " + what); };
  if (!(c.max_vel_x_mps > 0.0) || !(c.min_vel_x_mps >= 0.0) || c.min_vel_x_mps > c.max_vel_x_mps) {
    fail("need 0 <= min_vel_x <= max_vel_x, max_vel_x > 0");
  }
  if (!(c.max_rotational_vel_radps > 0.0) || !(c.min_in_place_rotational_vel_radps >= 0.0) ||
      c.min_in_place_rotational_vel_radps > c.max_rotational_vel_radps) {
    fail("need 0 <= min_in_place_rotational_vel <= max_rotational_vel");
  }
  if (!(c.acc_lim_x_mps2 > 0.0) || !(c.acc_lim_th_radps2 > 0.0)) fail("acceleration limits must be positive");
  if (!(c.controller_period_s > 0.0) || !(c.sim_time_s > 0.0) || !(c.sim_granularity_s > 0.0)) {
    fail("periods must be positive");
  }
  if (c.vx_samples < 1 || c.vth_samples < 1) fail("at least one sample per axis");
  if (!(c.xy_goal_tolerance_m > 0.0) || !(c.yaw_goal_tolerance_rad > 0.0)) fail("goal tolerances must be positive");
  if (c.rotate_to_path_done_rad > c.rotate_to_path_threshold_rad) fail("rotate_to_path_done above the threshold");
  if (!(c.replan_period_s >= 0.0) || !(c.unreachable_timeout_s >= 0.0)) fail("negative time");
  if (!(c.footprint_padding_m >= 0.0)) fail("negative footprint padding");
}

}  // namespace

std::string_view dwa_status_name(DwaResult::Status status) {
  switch (status) {
    case DwaResult::Status::kDriving: return "driving";
    case DwaResult::Status::kReached: return "reached";
    case DwaResult::Status::kUnreachable: return "unreachable";
  }
  return "unknown";
}

DwaConfig load_dwa_config(const config::YamlNode& node) {
  node.allow_only({"max_vel_x", "min_vel_x", "max_rotational_vel", "min_in_place_rotational_vel", "acc_lim_x",
                   "acc_lim_th", "controller_period", "sim_time", "sim_granularity", "vx_samples", "vth_samples",
                   "path_distance_bias", "goal_distance_bias", "occdist_scale", "speed_bias", "xy_goal_tolerance",
                   "yaw_goal_tolerance", "path_lookahead", "rotate_to_path_threshold", "rotate_to_path_done",
                   "footprint_padding", "replan_period", "unreachable_timeout", "planner"});
  DwaConfig c;
  c.max_vel_x_mps = node.number_or("max_vel_x", c.max_vel_x_mps, 0.01, 5.0, "m/s");
  c.min_vel_x_mps = node.number_or("min_vel_x", c.min_vel_x_mps, 0.0, 5.0, "m/s");
  if (c.min_vel_x_mps > c.max_vel_x_mps) node["min_vel_x"].fail("a value at most max_vel_x");
  c.max_rotational_vel_radps = node.number_or("max_rotational_vel", c.max_rotational_vel_radps, 0.01, 10.0, "rad/s");
  c.min_in_place_rotational_vel_radps =
      node.number_or("min_in_place_rotational_vel", c.min_in_place_rotational_vel_radps, 0.0, 10.0, "rad/s");
  if (c.min_in_place_rotational_vel_radps > c.max_rotational_vel_radps) {
    node["min_in_place_rotational_vel"].fail("a value at most max_rotational_vel");
  }
  c.acc_lim_x_mps2 = node.number_or("acc_lim_x", c.acc_lim_x_mps2, 0.01, 50.0, "m/s^2");
  c.acc_lim_th_radps2 = node.number_or("acc_lim_th", c.acc_lim_th_radps2, 0.01, 100.0, "rad/s^2");
  c.controller_period_s = node.number_or("controller_period", c.controller_period_s, 0.001, 10.0, "s");
  c.sim_time_s = node.number_or("sim_time", c.sim_time_s, 0.01, 30.0, "s");
  c.sim_granularity_s = node.number_or("sim_granularity", c.sim_granularity_s, 0.001, 1.0, "s");
  if (const auto n = node.optional("vx_samples")) c.vx_samples = static_cast<int>(n->integer(1, 200));
  if (const auto n = node.optional("vth_samples")) c.vth_samples = static_cast<int>(n->integer(1, 200));
  c.path_distance_bias = node.number_or("path_distance_bias", c.path_distance_bias, 0.0, 1000.0, "");
  c.goal_distance_bias = node.number_or("goal_distance_bias", c.goal_distance_bias, 0.0, 1000.0, "");
  c.occdist_scale = node.number_or("occdist_scale", c.occdist_scale, 0.0, 1000.0, "");
  c.speed_bias = node.number_or("speed_bias", c.speed_bias, 0.0, 1000.0, "");
  c.xy_goal_tolerance_m = node.number_or("xy_goal_tolerance", c.xy_goal_tolerance_m, 0.001, 5.0, "m");
  c.yaw_goal_tolerance_rad = node.number_or("yaw_goal_tolerance", c.yaw_goal_tolerance_rad, 0.001, 3.2, "rad");
  c.path_lookahead_m = node.number_or("path_lookahead", c.path_lookahead_m, 0.0, 10.0, "m");
  c.rotate_to_path_threshold_rad =
      node.number_or("rotate_to_path_threshold", c.rotate_to_path_threshold_rad, 0.0, 3.2, "rad");
  c.rotate_to_path_done_rad = node.number_or("rotate_to_path_done", c.rotate_to_path_done_rad, 0.0, 3.2, "rad");
  if (c.rotate_to_path_done_rad > c.rotate_to_path_threshold_rad) {
    node["rotate_to_path_done"].fail("a value at most rotate_to_path_threshold");
  }
  c.footprint_padding_m = node.number_or("footprint_padding", c.footprint_padding_m, 0.0, 1.0, "m");
  c.replan_period_s = node.number_or("replan_period", c.replan_period_s, 0.0, 60.0, "s");
  c.unreachable_timeout_s = node.number_or("unreachable_timeout", c.unreachable_timeout_s, 0.0, 600.0, "s");
  if (const auto p = node.optional("planner")) c.planner = load_grid_planner_config(*p);
  return c;
}

DwaPlanner::DwaPlanner(DwaConfig config) : config_(config), planner_(config.planner) { validate(config_); }

void DwaPlanner::reset() {
  path_.clear();
  path_s_.clear();
  robot_index_ = 0;
  have_goal_ = false;
  have_plan_time_ = false;
  xy_latched_ = false;
  rotating_to_path_ = false;
  forward_blocked_ = false;
  best_trajectory_.clear();
}

void DwaPlanner::brake(double v, double w, drivers::VelocityCommand* command) const {
  command->linear_mps = move_toward(v, 0.0, config_.acc_lim_x_mps2 * config_.controller_period_s);
  command->angular_radps = move_toward(w, 0.0, config_.acc_lim_th_radps2 * config_.controller_period_s);
}

void DwaPlanner::replan(const LocalCostmap& costmap, const drivers::Pose2D& pose, const drivers::Pose2D& goal,
                        drivers::TimeNs now) {
  path_ = planner_.plan(costmap, pose, goal);
  path_s_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) {
    path_s_[i] = path_s_[i - 1] + std::hypot(path_[i].x_m - path_[i - 1].x_m, path_[i].y_m - path_[i - 1].y_m);
  }
  robot_index_ = 0;
  have_plan_time_ = true;
  plan_time_ = now;
}

// The robot's place on the path: the nearest pose a little ahead of the last
// one (monotone between re-plans, so a path folding back is not a shortcut).
void DwaPlanner::advance_robot_index(const drivers::Pose2D& pose) {
  const double reach = path_s_[robot_index_] + config_.max_vel_x_mps * config_.sim_time_s + config_.path_lookahead_m;
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_i = robot_index_;
  for (std::size_t i = robot_index_; i < path_.size() && path_s_[i] <= reach; ++i) {
    const double d = std::hypot(path_[i].x_m - pose.x_m, path_[i].y_m - pose.y_m);
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  robot_index_ = best_i;
}

double DwaPlanner::heading_error_to_path(const drivers::Pose2D& pose) const {
  const double target = path_s_[robot_index_] + config_.path_lookahead_m;
  std::size_t i = robot_index_;
  while (i + 1 < path_.size() && path_s_[i] < target) ++i;
  const double dx = path_[i].x_m - pose.x_m;
  const double dy = path_[i].y_m - pose.y_m;
  if (std::hypot(dx, dy) < 1e-6) return 0.0;
  return drivers::wrap_angle(std::atan2(dy, dx) - pose.yaw_rad);
}

bool DwaPlanner::rotate_command(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                                double angle, drivers::VelocityCommand* command) {
  const double dt = config_.controller_period_s;
  const double min_w = config_.min_in_place_rotational_vel_radps;
  const double max_w = config_.max_rotational_vel_radps;
  // base_local_planner's rotateToGoal: speed = the angle left (1/s), slow
  // enough to stop on it, never below the in-place minimum...
  double rate = std::clamp(std::fabs(angle), min_w, max_w);
  rate = std::max(min_w, std::min(rate, std::sqrt(2.0 * config_.acc_lim_th_radps2 * std::fabs(angle))));
  const double target = sign_of(angle) * rate;
  // ... and, here, within the acceleration limit.
  command->angular_radps = std::clamp(target, w - config_.acc_lim_th_radps2 * dt, w + config_.acc_lim_th_radps2 * dt);
  command->linear_mps = move_toward(v, 0.0, config_.acc_lim_x_mps2 * dt);
  trajectory_.clear();
  // What the base will do before the next call (the command may still turn
  // the other way while it decelerates) ...
  const int period_steps = std::max(1, static_cast<int>(std::lround(dt / config_.sim_granularity_s)));
  const double h = dt / period_steps;
  drivers::Pose2D p = pose;
  for (int k = 0; k < period_steps; ++k) {
    const double mid = p.yaw_rad + 0.5 * command->angular_radps * h;
    p.x_m += command->linear_mps * h * std::cos(mid);
    p.y_m += command->linear_mps * h * std::sin(mid);
    p.yaw_rad += command->angular_radps * h;
    if (costmap.footprint_in_collision(p)) return false;
    trajectory_.push_back(p);
  }
  // ... and the swept footprint up to the target heading (or sim_time).
  const double sweep = std::min(std::fabs(angle), rate * config_.sim_time_s);
  const double step = std::max(1e-3, rate * config_.sim_granularity_s);
  for (double a = std::min(step, sweep);; a = std::min(a + step, sweep)) {
    const drivers::Pose2D q{pose.x_m, pose.y_m, pose.yaw_rad + sign_of(angle) * a};
    if (costmap.footprint_in_collision(q)) return false;
    trajectory_.push_back(q);
    if (a >= sweep) break;
  }
  best_trajectory_ = trajectory_;
  return true;
}

bool DwaPlanner::timed_out(drivers::TimeNs now) const {
  return now - last_admissible_ >= drivers::seconds_to_ns(config_.unreachable_timeout_s);
}

void DwaPlanner::track_goal(const drivers::Pose2D& goal, drivers::TimeNs now) {
  const bool goal_changed = !have_goal_ || std::fabs(goal.x_m - goal_.x_m) > 1e-6 ||
                            std::fabs(goal.y_m - goal_.y_m) > 1e-6 ||
                            std::fabs(drivers::wrap_angle(goal.yaw_rad - goal_.yaw_rad)) > 1e-6;
  if (goal_changed) {
    reset();
    have_goal_ = true;
    goal_ = goal;
    last_admissible_ = now;
  }
}

void DwaPlanner::turn_to_goal_heading(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                                      const drivers::Pose2D& goal, drivers::TimeNs now, DwaResult* result) {
  const double yaw_error = drivers::wrap_angle(goal.yaw_rad - pose.yaw_rad);
  if (std::fabs(yaw_error) <= config_.yaw_goal_tolerance_rad) {
    brake(v, w, &result->command);
    result->status = DwaResult::Status::kReached;
    last_admissible_ = now;
    return;
  }
  // The short way round, else the long way.
  for (const double angle : {yaw_error, yaw_error - sign_of(yaw_error) * 2.0 * std::numbers::pi}) {
    ++result->sampled;
    if (rotate_command(costmap, pose, v, w, angle, &result->command)) {
      result->admissible = 1;
      last_admissible_ = now;
      return;
    }
  }
  brake(v, w, &result->command);
  if (timed_out(now)) result->status = DwaResult::Status::kUnreachable;
}

bool DwaPlanner::rotate_to_path(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                                double heading_error, drivers::TimeNs now, DwaResult* result) {
  rotating_to_path_ = std::fabs(heading_error) >
                      (rotating_to_path_ ? config_.rotate_to_path_done_rad : config_.rotate_to_path_threshold_rad);
  if (!rotating_to_path_) return false;
  result->sampled = 1;
  if (rotate_command(costmap, pose, v, w, heading_error, &result->command)) {
    result->admissible = 1;
    if (!forward_blocked_) last_admissible_ = now;
    if (timed_out(now)) {
      brake(v, w, &result->command);
      result->status = DwaResult::Status::kUnreachable;
    }
    return true;
  }
  rotating_to_path_ = false;  // blocked: let the sampled arcs find a way
  return false;
}

std::vector<double> DwaPlanner::angular_samples(double w) const {
  const double dt = config_.controller_period_s;
  double w_lo = 0.0, w_hi = 0.0;
  dynamic_window(w, -config_.max_rotational_vel_radps, config_.max_rotational_vel_radps,
                 config_.acc_lim_th_radps2 * dt, &w_lo, &w_hi);
  const int nw = config_.vth_samples;
  std::vector<double> ws(static_cast<std::size_t>(nw));
  for (int j = 0; j < nw; ++j) ws[j] = nw == 1 ? 0.5 * (w_lo + w_hi) : w_lo + (w_hi - w_lo) * j / (nw - 1);
  if (w_lo <= 0.0 && w_hi >= 0.0) {
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < ws.size(); ++j) {
      if (std::fabs(ws[j]) < std::fabs(ws[nearest])) nearest = j;
    }
    ws[nearest] = 0.0;
  }
  return ws;
}

// Nearest point of the path stretch [robot_index_, last_segment] to (x, y):
// its distance and arc length.
void DwaPlanner::project_on_path(std::size_t last_segment, double x, double y, double* dist, double* along) const {
  const double rx = path_[robot_index_].x_m - x;
  const double ry = path_[robot_index_].y_m - y;
  double best2 = rx * rx + ry * ry;
  *along = path_s_[robot_index_];
  for (std::size_t s = robot_index_; s < last_segment; ++s) {
    const double ax = path_[s].x_m;
    const double ay = path_[s].y_m;
    const double bx = path_[s + 1].x_m - ax;
    const double by = path_[s + 1].y_m - ay;
    const double len2 = bx * bx + by * by;
    const double t = len2 > 0.0 ? std::clamp(((x - ax) * bx + (y - ay) * by) / len2, 0.0, 1.0) : 0.0;
    const double dx = ax + t * bx - x;
    const double dy = ay + t * by - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best2) {
      best2 = d2;
      *along = path_s_[s] + t * (path_s_[s + 1] - path_s_[s]);
    }
  }
  *dist = std::sqrt(best2);
}

// Line 4: constant (vs, wsamp) for `steps` steps of h, midpoint rule on the
// arc. False when it collides; else what line 8 scores.
bool DwaPlanner::simulate_arc(const LocalCostmap& costmap, const drivers::Pose2D& pose, double vs, double wsamp,
                              const ArcSampling& sampling, ArcOutcome* out) const {
  const int steps = sampling.steps;
  const double h = sampling.h;
  double x = pose.x_m;
  double y = pose.y_m;
  double th = pose.yaw_rad;
  std::uint8_t occ = 0;
  bool tight = false;  // closer than footprint_padding to an obstacle somewhere
  double path_dist = 0.0;
  double along = 0.0;
  // The mid-step heading turns by w h each step: rotate its unit vector.
  double hc = std::cos(th + 0.5 * wsamp * h);
  double hs = std::sin(th + 0.5 * wsamp * h);
  const double rc = std::cos(wsamp * h);
  const double rs = std::sin(wsamp * h);
  for (int k = 0; k < steps; ++k) {
    x += vs * h * hc;
    y += vs * h * hs;
    th += wsamp * h;
    const double nc = hc * rc - hs * rs;
    hs = hs * rc + hc * rs;
    hc = nc;
    const drivers::Pose2D p{x, y, th};
    if (!tight && costmap.footprint_in_collision(p, config_.footprint_padding_m)) tight = true;
    if (tight && costmap.footprint_in_collision(p)) return false;
    const std::uint8_t c = costmap.cost_at(x, y);
    if (c != kCostNoInformation) occ = std::max(occ, c);
    if ((k + 1) % sampling.stride == 0 || k + 1 == steps) {
      double d = 0.0;
      project_on_path(sampling.last_segment, x, y, &d, &along);
      path_dist = std::max(path_dist, d);
    }
  }
  out->occ = occ;
  out->tight = tight;
  out->path_dist = path_dist;
  out->along = along;
  return true;
}

bool DwaPlanner::sample_arcs(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                             drivers::TimeNs now, DwaResult* result) {
  const double dt = config_.controller_period_s;
  double v_lo = 0.0, v_hi = 0.0;
  dynamic_window(v, config_.min_vel_x_mps, config_.max_vel_x_mps, config_.acc_lim_x_mps2 * dt, &v_lo, &v_hi);
  const std::vector<double> ws = angular_samples(w);
  const int nv = config_.vx_samples;
  ArcSampling sampling;
  sampling.steps = std::max(1, static_cast<int>(std::lround(config_.sim_time_s / config_.sim_granularity_s)));
  sampling.h = config_.sim_time_s / sampling.steps;
  const double res = costmap.resolution_m();
  // The stretch of path a trajectory may end near.
  const double s_hi = path_s_[robot_index_] + config_.max_vel_x_mps * config_.sim_time_s + config_.path_lookahead_m;
  sampling.last_segment = robot_index_;
  while (sampling.last_segment + 1 < path_.size() && path_s_[sampling.last_segment] < s_hi) ++sampling.last_segment;
  const double s_end = path_s_.back();
  // The path distance is checked every ~0.2 s of the trajectory, not only at
  // its end (base_local_planner): an arc must not cut a corner the path goes
  // around, which with a rectangular footprint ends boxed in at the corner.
  sampling.stride = std::max(1, static_cast<int>(std::lround(0.2 / sampling.h)));

  double best_score = std::numeric_limits<double>::infinity();
  double best_v = 0.0;
  double best_w = 0.0;
  for (int i = 0; i < nv; ++i) {
    const double vs = nv == 1 ? v_hi : v_hi - (v_hi - v_lo) * i / (nv - 1);
    for (const double wsamp : ws) {
      ++result->sampled;
      ArcOutcome arc;
      if (!simulate_arc(costmap, pose, vs, wsamp, sampling, &arc)) continue;  // lines 5-6
      ++result->admissible;
      // Line 8: off the path, left to go along it (from the end), obstacle
      // proximity, speed.
      const double score = config_.path_distance_bias * arc.path_dist / res +
                           config_.goal_distance_bias * (s_end - arc.along) / res +
                           config_.occdist_scale * static_cast<double>(arc.occ) +
                           config_.speed_bias * (1.0 - vs / config_.max_vel_x_mps) + (arc.tight ? kTightPenalty : 0.0);
      if (score < best_score) {  // line 9; strict: the first of equals wins
        best_score = score;
        best_v = vs;
        best_w = wsamp;
      }
    }
  }

  forward_blocked_ = result->admissible == 0;
  if (result->admissible == 0) return false;
  result->command.linear_mps = best_v;
  result->command.angular_radps = best_w;
  last_admissible_ = now;
  keep_best_arc(pose, best_v, best_w, sampling);
  return true;
}

void DwaPlanner::keep_best_arc(const drivers::Pose2D& pose, double best_v, double best_w, const ArcSampling& sampling) {
  const double h = sampling.h;
  double x = pose.x_m;
  double y = pose.y_m;
  double th = pose.yaw_rad;
  best_trajectory_.reserve(static_cast<std::size_t>(sampling.steps));
  for (int k = 0; k < sampling.steps; ++k) {
    const double mid = th + 0.5 * best_w * h;
    x += best_v * h * std::cos(mid);
    y += best_v * h * std::sin(mid);
    th += best_w * h;
    best_trajectory_.push_back({x, y, th});
  }
}

void DwaPlanner::escape_in_place(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                                 double heading_error, drivers::TimeNs now, DwaResult* result) {
  const double escape = sign_of(heading_error) * std::max(std::fabs(heading_error), config_.rotate_to_path_threshold_rad);
  for (const double angle : {escape, -escape, 0.5 * escape, -0.5 * escape, 0.25 * escape, -0.25 * escape}) {
    ++result->sampled;
    if (rotate_command(costmap, pose, v, w, angle, &result->command)) {
      ++result->admissible;
      if (timed_out(now)) {
        brake(v, w, &result->command);
        result->status = DwaResult::Status::kUnreachable;
      }
      return;
    }
  }
  brake(v, w, &result->command);
  if (timed_out(now)) result->status = DwaResult::Status::kUnreachable;
}

DwaResult DwaPlanner::compute(const LocalCostmap& costmap, const drivers::Pose2D& pose, double v, double w,
                              const drivers::Pose2D& goal, drivers::TimeNs now) {
  DwaResult result;
  result.command.stamp_ns = now;
  result.command.frame = "base_link";
  track_goal(goal, now);
  best_trajectory_.clear();

  // 1. At the goal position: turn to the goal heading, then stop.
  if (std::hypot(goal.x_m - pose.x_m, goal.y_m - pose.y_m) <= config_.xy_goal_tolerance_m) xy_latched_ = true;
  if (xy_latched_) {
    turn_to_goal_heading(costmap, pose, v, w, goal, now, &result);
    return result;
  }

  // 2. The global path.
  if (!have_plan_time_ || config_.replan_period_s <= 0.0 ||
      now - plan_time_ >= drivers::seconds_to_ns(config_.replan_period_s)) {
    replan(costmap, pose, goal, now);
  }
  if (path_.empty()) {
    brake(v, w, &result.command);
    result.status = DwaResult::Status::kUnreachable;
    return result;
  }
  advance_robot_index(pose);

  // 3. A path behind or beside the robot: turn in place first.
  const double heading_error = heading_error_to_path(pose);
  if (rotate_to_path(costmap, pose, v, w, heading_error, now, &result)) return result;

  // 4. Algorithm 3, lines 2-9.
  if (sample_arcs(costmap, pose, v, w, now, &result)) return result;

  // 5. Boxed in ahead: turn in place, toward the path's side first, by
  // smaller angles when the larger ones collide; or stop.
  escape_in_place(costmap, pose, v, w, heading_error, now, &result);
  return result;
}

}  // namespace nav
