#include "nav/reactive_config.h"

#include <numbers>

namespace nav {

ReactiveConfig load_reactive_config(const config::YamlNode& n) {
  n.allow_only({"dto_max", "dto_min", "resume", "min_speed", "a_max", "front", "back", "footprint_half_width", "sweep_margin",
                "half_width", "turn_rate", "turn_sweep_deg", "stopped_speed", "backoff_speed", "backoff_distance", "max_backoffs",
                "freespace_gain", "max_angular"});
  constexpr double kDeg = std::numbers::pi / 180.0;
  ReactiveConfig c;
  c.dto_max_m = n.number_or("dto_max", c.dto_max_m, 0.05, 10.0, "m");
  c.dto_min_m = n.number_or("dto_min", c.dto_min_m, 0.0, 10.0, "m");
  if (c.dto_min_m >= c.dto_max_m) n[n.has("dto_min") ? "dto_min" : "dto_max"].fail("dto_min below dto_max");
  c.resume_m = n.number_or("resume", c.resume_m, c.dto_min_m, 20.0, "m");
  c.min_speed_mps = n.number_or("min_speed", c.min_speed_mps, 0.005, 1.0, "m/s");
  c.a_max_mps2 = n.number_or("a_max", c.a_max_mps2, 0.05, 20.0, "m/s^2");
  c.front_m = n.number_or("front", c.front_m, 0.0, 5.0, "m");
  c.back_m = n.number_or("back", c.back_m, 0.0, 5.0, "m");
  c.footprint_half_width_m = n.number_or("footprint_half_width", c.footprint_half_width_m, 0.01, 5.0, "m");
  c.sweep_margin_m = n.number_or("sweep_margin", c.sweep_margin_m, 0.0, 1.0, "m");
  c.half_width_m = n.number_or("half_width", c.half_width_m, 0.05, 5.0, "m");
  c.turn_rate_radps = n.number_or("turn_rate", c.turn_rate_radps, 0.05, 5.0, "rad/s");
  c.turn_sweep_rad = n.number_or("turn_sweep_deg", c.turn_sweep_rad / kDeg, 1.0, 90.0, "deg") * kDeg;
  c.stopped_mps = n.number_or("stopped_speed", c.stopped_mps, 0.001, 0.5, "m/s");
  if (c.stopped_mps >= c.min_speed_mps) n[n.has("stopped_speed") ? "stopped_speed" : "min_speed"].fail("stopped_speed below min_speed");
  c.backoff_speed_mps = n.number_or("backoff_speed", c.backoff_speed_mps, 0.01, 1.0, "m/s");
  c.backoff_m = n.number_or("backoff_distance", c.backoff_m, 0.01, 2.0, "m");
  if (const auto m = n.optional("max_backoffs")) c.max_backoffs = static_cast<int>(m->integer(0, 20));
  c.freespace_gain = n.number_or("freespace_gain", c.freespace_gain, 0.0, 10.0, "rad/s per rad");
  c.max_angular_radps = n.number_or("max_angular", c.max_angular_radps, 0.05, 10.0, "rad/s");
  return c;
}

}  // namespace nav
