#include "nav/area_of_interest.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nav {

AoiConfig load_aoi_config(const config::YamlNode& n) {
  n.allow_only({"laser_x", "laser_z", "robot_height", "front", "d_min_slow", "d_min_fast", "max_speed", "d_min_top",
                "top_speed", "look_up_slow_deg", "travel_per_nod", "min_rate_deg", "max_rate_deg"});
  constexpr double kDeg = std::numbers::pi / 180.0;
  AoiConfig c;
  c.laser_x_m = n.number_or("laser_x", c.laser_x_m, -2.0, 2.0, "m");
  c.laser_z_m = n.number_or("laser_z", c.laser_z_m, 0.01, 3.0, "m");
  c.robot_height_m = n.number_or("robot_height", c.robot_height_m, 0.01, 3.0, "m");
  c.front_m = n.number_or("front", c.front_m, 0.0, 2.0, "m");
  c.d_min_slow_m = n.number_or("d_min_slow", c.d_min_slow_m, 0.05, 10.0, "m");
  c.d_min_fast_m = n.number_or("d_min_fast", c.d_min_fast_m, 0.05, 10.0, "m");
  c.max_speed_mps = n.number_or("max_speed", c.max_speed_mps, 0.01, 10.0, "m/s");
  c.d_min_top_m = n.number_or("d_min_top", std::max(c.d_min_top_m, c.d_min_fast_m), c.d_min_fast_m, 10.0, "m");
  c.top_speed_mps = n.number_or("top_speed", std::max(c.top_speed_mps, c.max_speed_mps), c.max_speed_mps, 10.0, "m/s");
  c.look_up_slow_rad = n.number_or("look_up_slow_deg", c.look_up_slow_rad / kDeg, 0.0, 60.0, "deg") * kDeg;
  c.travel_per_nod_m = n.number_or("travel_per_nod", c.travel_per_nod_m, 0.01, 5.0, "m");
  // The servo's pitch-rate limits, per scan: the paper's 1..6 deg (section 3.3).
  // Read only when given: a degree round trip of the defaults is not bit-exact.
  if (n.has("min_rate_deg")) c.min_rate_rad = n["min_rate_deg"].number(0.01, 30.0, "deg per scan") * kDeg;
  if (n.has("max_rate_deg")) c.max_rate_rad = n["max_rate_deg"].number(c.min_rate_rad / kDeg, 30.0, "deg per scan") * kDeg;
  return c;
}

double aoi_look_ahead_m(const AoiConfig& c, double speed_mps) {
  const double v = std::fabs(speed_mps);
  if (v <= c.max_speed_mps) return c.d_min_slow_m + v / c.max_speed_mps * (c.d_min_fast_m - c.d_min_slow_m);
  // Beyond the paper's range (section 3.3 asks d_min to suit the speed): a
  // longer look-ahead, so that braking from the top speed fits into it.
  if (c.top_speed_mps <= c.max_speed_mps) return c.d_min_fast_m;
  const double g = std::min(1.0, (v - c.max_speed_mps) / (c.top_speed_mps - c.max_speed_mps));
  return c.d_min_fast_m + g * (c.d_min_top_m - c.d_min_fast_m);
}

double aoi_nod_period_s(const AoiConfig& c, double speed_mps) {
  const drivers::ServoCommand cmd = area_of_interest(c, speed_mps);
  return 2.0 * (cmd.pitch_max_rad - cmd.pitch_min_rad) / cmd.rate_rad_per_scan * c.scan_period_s;
}

drivers::ServoCommand area_of_interest(const AoiConfig& c, double speed_mps) {
  const double f = std::clamp(std::fabs(speed_mps) / c.max_speed_mps, 0.0, 1.0);
  const double d_min = aoi_look_ahead_m(c, speed_mps);
  const double ahead = std::max(0.05, d_min + c.front_m - c.laser_x_m);  // from the pitch axis
  drivers::ServoCommand cmd;
  // The lower bound: beams reach the floor at d_min; the upper: they reach
  // the corridor's top there (Figure 4), or higher when slow.
  cmd.pitch_max_rad = std::atan2(c.laser_z_m, ahead);
  const double corridor_top = std::atan2(c.robot_height_m - c.laser_z_m, ahead);
  cmd.pitch_min_rad = -std::max(corridor_top, (1.0 - f) * c.look_up_slow_rad);
  // Fast enough that the robot moves at most travel_per_nod per full nod.
  const double span = cmd.pitch_max_rad - cmd.pitch_min_rad;
  const double scans_per_nod = std::fabs(speed_mps) > 1e-6 ? c.travel_per_nod_m / (std::fabs(speed_mps) * c.scan_period_s) : 1e9;
  cmd.rate_rad_per_scan = std::clamp(2.0 * span / scans_per_nod, c.min_rate_rad, c.max_rate_rad);
  return cmd;
}

drivers::ServoCommand horizontal_scanner() {
  drivers::ServoCommand cmd;
  cmd.pitch_min_rad = cmd.pitch_max_rad = 0.0;
  cmd.rate_rad_per_scan = 0.0;
  return cmd;
}

}  // namespace nav
