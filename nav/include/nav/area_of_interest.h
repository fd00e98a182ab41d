#pragma once
#include "config/yaml_node.h"
#include "drivers/laser_scan.h"

namespace nav {

// Adapting the nodding scanner's area of interest and pitch rate to the
// robot's speed (first paper, section 3.3): fast, the AOI shrinks to the
// virtual corridor seen in full from d_min on; slow, it also looks up at the
// walls.
struct AoiConfig {
  double laser_x_m = 0.12;          // the pitch axis ahead of base_link (m)
  double laser_z_m = 0.357;         // its height (m)
  double robot_height_m = 0.535;    // the corridor's top (m)
  double front_m = 0.23;            // the robot's front ahead of base_link (m)
  double d_min_slow_m = 0.6;        // d_min standing still (m, from the front)
  double d_min_fast_m = 1.2;        // d_min at max_speed (m, from the front)
  double max_speed_mps = 0.6;       // the speed of d_min_fast, and the slowest that looks no higher than the corridor (m/s)
  double d_min_top_m = 1.5;         // d_min at top_speed: faster needs a longer look-ahead to stop in (m, from the front)
  double top_speed_mps = 1.2;       // the Pioneer's max_linear_speed (m/s)
  double look_up_slow_rad = 0.4363; // upper bound when standing still (25 deg up), to see walls
  double travel_per_nod_m = 0.10;   // the robot may move at most this far per full nod (m)
  double min_rate_rad = 0.0175;     // pitch change per scan, bounds (1 deg ...   (YAML: min_rate_deg, max_rate_deg)
  double max_rate_rad = 0.1047;     // ... 6 deg)
  double scan_period_s = 0.01332;   // (s)
};
AoiConfig load_aoi_config(const config::YamlNode& node);

// The servo command for driving at `speed_mps`.
drivers::ServoCommand area_of_interest(const AoiConfig& config, double speed_mps);

// d_min at `speed_mps` (m, from the front): where the lowest beam meets the
// floor, from which on the whole corridor is seen in one nod. Linear from
// d_min_slow at rest to d_min_fast at max_speed, then to d_min_top at
// top_speed (held beyond).
double aoi_look_ahead_m(const AoiConfig& config, double speed_mps);
// One full nod (down and up) of area_of_interest(config, speed_mps) (s).
double aoi_nod_period_s(const AoiConfig& config, double speed_mps);

// The 2D baseline: the scanner held horizontal.
drivers::ServoCommand horizontal_scanner();

}  // namespace nav
