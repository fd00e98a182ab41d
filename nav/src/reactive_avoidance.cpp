#include "nav/reactive_avoidance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nav {

ReactiveConfig load_reactive_config(const config::YamlNode& n) {
  n.allow_only({"dto_max", "dto_min", "resume", "front", "half_width", "turn_rate", "freespace_gain", "max_angular"});
  ReactiveConfig c;
  c.dto_max_m = n.number_or("dto_max", c.dto_max_m, 0.05, 10.0, "m");
  c.dto_min_m = n.number_or("dto_min", c.dto_min_m, 0.0, 10.0, "m");
  if (c.dto_min_m >= c.dto_max_m) n["dto_min"].fail("a value below dto_max");
  c.resume_m = n.number_or("resume", c.resume_m, c.dto_min_m, 20.0, "m");
  c.front_m = n.number_or("front", c.front_m, 0.0, 5.0, "m");
  c.half_width_m = n.number_or("half_width", c.half_width_m, 0.05, 5.0, "m");
  c.turn_rate_radps = n.number_or("turn_rate", c.turn_rate_radps, 0.05, 5.0, "rad/s");
  c.freespace_gain = n.number_or("freespace_gain", c.freespace_gain, 0.0, 10.0, "rad/s per rad");
  c.max_angular_radps = n.number_or("max_angular", c.max_angular_radps, 0.05, 10.0, "rad/s");
  return c;
}

double freespace_orientation(const perception::VirtualMap& obstacles, const ReactiveConfig& c) {
  // Equation (5), with (6) f_theta = cos(theta / 1.2) and (7) a sigmoid in
  // the distance whose inflection is dto_max and whose slope is set by dto_min.
  double s = 0.0, k = 0.0;
  for (int b = 0; b < obstacles.size(); ++b) {
    const perception::MapPoint& p = obstacles.at(b);
    const double f_theta = std::cos(p.theta_rad / 1.2);
    const double f_d = 1.0 / (1.0 + std::exp(-(p.d_m - c.dto_max_m) / std::max(c.dto_min_m, 1e-3)));
    s += std::sin(p.theta_rad) * f_theta * f_d;
    k += std::cos(p.theta_rad) * f_theta * f_d;
  }
  return std::atan2(s, k);
}

double corridor_clearance(const perception::VirtualMap& obstacles, const ReactiveConfig& c) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < obstacles.size(); ++b) {
    const perception::MapPoint& p = obstacles.at(b);
    if (p.dummy || p.x_m <= 0.0 || std::fabs(p.y_m) > c.half_width_m) continue;
    nearest = std::min(nearest, std::max(0.0, p.x_m - c.front_m));
  }
  return nearest;
}

drivers::VelocityCommand ReactiveAvoidance::step(const perception::VirtualMap& obstacles,
                                                  const drivers::VelocityCommand& desired) {
  drivers::VelocityCommand out = desired;
  clearance_ = corridor_clearance(obstacles, config_);
  const double alpha = freespace_orientation(obstacles, config_);
  if (turn_direction_ != 0 && clearance_ > config_.resume_m) turn_direction_ = 0;
  if (turn_direction_ == 0 && desired.linear_mps > 0.0 && clearance_ < config_.dto_min_m) {
    // Behaviour 2: stopped; turn toward the free side (left when undecided).
    turn_direction_ = alpha < 0.0 ? -1 : 1;
  }
  if (turn_direction_ != 0) {
    out.linear_mps = 0.0;
    out.angular_radps = turn_direction_ * config_.turn_rate_radps;
    return out;
  }
  // Behaviour 1: slow down linearly between dto_max and dto_min.
  if (desired.linear_mps > 0.0) {
    const double scale = std::clamp((clearance_ - config_.dto_min_m) / (config_.dto_max_m - config_.dto_min_m), 0.0, 1.0);
    out.linear_mps = desired.linear_mps * scale;
  }
  // Behaviour 3: steer toward the freespace orientation.
  out.angular_radps = std::clamp(desired.angular_radps + config_.freespace_gain * alpha, -config_.max_angular_radps,
                                 config_.max_angular_radps);
  return out;
}

}  // namespace nav
