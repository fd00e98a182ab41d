// The behaviours of the first paper's section 5 as a state machine with
// guaranteed progress (issue 12); the states and transitions are listed in
// the header and in docs/reactive.md.
#include "nav/reactive_avoidance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nav {
namespace {

constexpr double kFullCircleRad = 2.0 * std::numbers::pi;
constexpr double kTimeSlack = 1.5;  // a state's time budget: this times its nominal duration

}  // namespace

std::string_view status_word(ReactiveState state) {
  switch (state) {
    case ReactiveState::kDriving: return "driving";
    case ReactiveState::kTurning: return "turning";
    case ReactiveState::kBackingOff: return "backing_off";
    case ReactiveState::kBlocked: return "blocked";
  }
  return "";
}

drivers::VelocityCommand ReactiveAvoidance::step(const perception::VirtualMap& obstacles, const drivers::VelocityCommand& desired,
                                                  const drivers::Odometry& odometry, drivers::TimeNs now_ns) {
  clearance_ = corridor_clearance(obstacles, config_);
  const Situation s{obstacles, clearance_, std::max({0.0, odometry.linear_mps, last_linear_mps_}),
                    freespace_orientation(obstacles, config_), odometry, now_ns};
  const double dt = drivers::ns_to_seconds(now_ns - last_step_ns_);
  if (state_ == ReactiveState::kTurning) {  // what the last step's turn achieved
    turn_time_s_ += dt;
    turned_rad_ += drivers::angle_diff(odometry.pose.yaw_rad, last_yaw_rad_);
  }
  last_yaw_rad_ = odometry.pose.yaw_rad;
  last_step_ns_ = now_ns;
  drivers::VelocityCommand out = desired;
  if (desired.linear_mps > 0.0) {
    update_state(s);
    out = command(s, desired);
  } else if (state_ != ReactiveState::kDriving) {
    enter(ReactiveState::kDriving, s);
  }
  last_linear_mps_ = out.linear_mps;
  return out;
}

void ReactiveAvoidance::enter(ReactiveState state, const Situation& s) {
  if (state == ReactiveState::kDriving) episode_open_ = true;
  state_ = state;
  entered_ns_ = s.now_ns;
  entry_pose_ = s.odometry.pose;
}

void ReactiveAvoidance::end_episode_after_progress(const Situation& s) {
  // An episode ends only once the robot has driven clear of where it began:
  // backing off out of a dead end frees the corridor, and resetting the
  // budgets there would drive it back in, back it off again and so on
  // without end (a livelock that never reports "blocked").
  if (!episode_open_) return;
  const double driven = std::hypot(s.odometry.pose.x_m - entry_pose_.x_m, s.odometry.pose.y_m - entry_pose_.y_m);
  if (driven < config_.resume_m + config_.backoff_m) return;
  turned_rad_ = 0;
  turn_time_s_ = 0;
  flipped_ = false;
  backoffs_ = 0;
  exhausted_ = false;
  episode_open_ = false;
}

void ReactiveAvoidance::update_state(const Situation& s) {
  switch (state_) {
    case ReactiveState::kDriving:
      end_episode_after_progress(s);
      // Behaviour 2 begins where behaviour 1's ramp ends: no dead zone.
      if (s.clearance_m < stop_distance_m(config_, s.speed_mps)) {
        direction_ = s.alpha_rad < 0.0 ? -1 : 1;  // toward free space; left when undecided
        enter(ReactiveState::kTurning, s);
        update_turning(s);
      }
      return;
    case ReactiveState::kTurning: return update_turning(s);
    case ReactiveState::kBackingOff: return update_backing_off(s);
    case ReactiveState::kBlocked: return update_blocked(s);
  }
}

void ReactiveAvoidance::update_turning(const Situation& s) {
  if (!standing(s)) return;  // stop first: the sweep check is for turns on the spot
  if (s.clearance_m > config_.resume_m) return enter(ReactiveState::kDriving, s);
  const double full_circle_s = kFullCircleRad / config_.turn_rate_radps;
  if (std::fabs(turned_rad_) >= kFullCircleRad || turn_time_s_ >= kTimeSlack * full_circle_s) {
    // Looked all round and found no free corridor: a dead end.
    exhausted_ = true;
    return enter(ReactiveState::kBlocked, s);
  }
  if (turn_is_safe(s.map, config_, direction_)) return;
  if (!flipped_ && turn_is_safe(s.map, config_, -direction_)) {
    direction_ = -direction_;
    flipped_ = true;
    return;
  }
  stop_nothing_safe(s);
}

void ReactiveAvoidance::update_backing_off(const Situation& s) {
  if (s.clearance_m > config_.resume_m) return enter(ReactiveState::kDriving, s);
  const double backed = std::hypot(s.odometry.pose.x_m - entry_pose_.x_m, s.odometry.pose.y_m - entry_pose_.y_m);
  const double budget_s = kTimeSlack * config_.backoff_m / config_.backoff_speed_mps;
  if (backed >= config_.backoff_m || seconds_in_state(s) >= budget_s ||
      !backoff_is_safe(s.map, config_, config_.backoff_m - backed)) {
    flipped_ = false;  // from the new place both directions are worth a try
    enter(ReactiveState::kTurning, s);
  }
}

void ReactiveAvoidance::update_blocked(const Situation& s) {
  if (s.clearance_m > config_.resume_m) return enter(ReactiveState::kDriving, s);
  if (exhausted_) return;
  if (can_turn(s)) {
    enter(ReactiveState::kTurning, s);
    update_turning(s);
  } else if (can_back_off(s)) {
    ++backoffs_;
    enter(ReactiveState::kBackingOff, s);
  }
}

bool ReactiveAvoidance::can_turn(const Situation& s) const {
  return turn_is_safe(s.map, config_, direction_) || (!flipped_ && turn_is_safe(s.map, config_, -direction_));
}

bool ReactiveAvoidance::can_back_off(const Situation& s) const {
  return backoffs_ < config_.max_backoffs && backoff_is_safe(s.map, config_, config_.backoff_m);
}

void ReactiveAvoidance::stop_nothing_safe(const Situation& s) {
  // The paper's alternative to turning: move backwards into free space.
  if (can_back_off(s)) {
    ++backoffs_;
    return enter(ReactiveState::kBackingOff, s);
  }
  enter(ReactiveState::kBlocked, s);
}

drivers::VelocityCommand ReactiveAvoidance::command(const Situation& s, const drivers::VelocityCommand& desired) const {
  drivers::VelocityCommand out = desired;
  switch (state_) {
    case ReactiveState::kDriving:
      out.linear_mps = drive_speed(s, desired.linear_mps);
      // Behaviour 3: steer toward the freespace orientation.
      out.angular_radps = std::clamp(desired.angular_radps + config_.freespace_gain * s.alpha_rad, -config_.max_angular_radps,
                                     config_.max_angular_radps);
      break;
    case ReactiveState::kTurning:
      out.linear_mps = 0.0;
      out.angular_radps = standing(s) ? direction_ * config_.turn_rate_radps : 0.0;
      break;
    case ReactiveState::kBackingOff:
      out.linear_mps = -config_.backoff_speed_mps;
      out.angular_radps = 0.0;
      break;
    case ReactiveState::kBlocked:
      out.linear_mps = 0.0;
      out.angular_radps = 0.0;
      break;
  }
  return out;
}

double ReactiveAvoidance::drive_speed(const Situation& s, double desired_mps) const {
  // Behaviour 1: linear from the desired speed at the slow-down distance
  // down to min_speed at the stop distance, both grown with the speed.
  // Deviation from the paper: its ramp ends at zero where the stop begins,
  // which leaves the robot creeping for ever just outside the stop distance.
  const double floor = std::min(desired_mps, config_.min_speed_mps);
  const double stop = stop_distance_m(config_, s.speed_mps), slow = slow_down_distance_m(config_, s.speed_mps);
  const double f = std::clamp((s.clearance_m - stop) / (slow - stop), 0.0, 1.0);
  double v = floor + (desired_mps - floor) * f;
  // Never faster than it can stop from short of dto_min.
  v = std::min(v, speed_to_stop_within(config_, s.clearance_m - config_.dto_min_m));
  return std::max(v, floor);
}

}  // namespace nav
