#include "sim/nodding_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

NoddingServo::NoddingServo(const ServoConfig& config) : config_(config), pitch_(config.pitch_min_rad) {
  if (config.scan_period_ns <= 0) throw std::invalid_argument("NoddingServo: scan period must be positive");
}

void NoddingServo::command(const drivers::ServoCommand& c) {
  const double lo = std::clamp(std::min(c.pitch_min_rad, c.pitch_max_rad), -config_.limit_rad, config_.limit_rad);
  const double hi = std::clamp(std::max(c.pitch_min_rad, c.pitch_max_rad), -config_.limit_rad, config_.limit_rad);
  config_.pitch_min_rad = lo;
  config_.pitch_max_rad = hi;
  config_.rate_rad_per_scan = std::max(0.0, std::isfinite(c.rate_rad_per_scan) ? c.rate_rad_per_scan : 0.0);
}

void NoddingServo::advance_to(drivers::TimeNs t_ns) {
  if (t_ns <= now_ns_) return;
  double remaining = drivers::ns_to_seconds(t_ns - now_ns_);
  now_ns_ = t_ns;
  const double speed = config_.rate_rad_per_scan / drivers::ns_to_seconds(config_.scan_period_ns);  // rad/s
  const double lo = config_.pitch_min_rad, hi = config_.pitch_max_rad;
  if (speed <= 0.0 || hi - lo <= 0.0) {
    // Holding (a fixed scanner, the 2D baseline): sit at the nearest
    // admissible pitch.
    pitch_ = std::clamp(pitch_, lo, hi);
    return;
  }
  // Outside the new bounds after a command: head back in at the same speed.
  if (pitch_ < lo) direction_ = 1.0;
  if (pitch_ > hi) direction_ = -1.0;
  while (remaining > 0.0) {
    const double target = direction_ > 0 ? hi : lo;
    const double needed = std::fabs(target - pitch_) / speed;
    if (needed > remaining) {
      pitch_ += direction_ * speed * remaining;
      return;
    }
    remaining -= needed;
    pitch_ = target;
    direction_ = -direction_;  // bounce at the bound
  }
}

double NoddingServo::encoder_rad() const {
  const double q = config_.encoder_resolution_rad;
  return q > 0.0 ? std::round(pitch_ / q) * q : pitch_;
}

}  // namespace sim
