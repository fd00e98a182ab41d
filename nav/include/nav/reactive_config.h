#pragma once
#include "config/yaml_node.h"

namespace nav {

// The reactive behaviours' parameters (first paper, section 5). Distances
// named "from the front" are measured from the robot's front edge, the one
// reference point of the slow-down and stop thresholds, the corridor and the
// freespace weighting f_d (equation 7).
struct ReactiveConfig {
  // Thresholds at standstill; each grows with the speed by the stopping
  // distance (braking.h).
  double dto_max_m = 0.8;          // slow down when an obstacle in the corridor is nearer than this (m, from the front)
  double dto_min_m = 0.3;          // stop below this (m, from the front)
  double resume_m = 0.55;          // turning ends once the corridor is free this far (m, from the front): the hysteresis
  double min_speed_mps = 0.05;     // the slow-down ramp ends here, not at zero: no creeping dead zone (m/s)
  double a_max_mps2 = 1.0;         // braking the stop distances assume: the Pioneer's max_linear_accel (m/s^2)
  double reaction_s = 0.06332;     // obstacle measured to braking begun: scan + control periods + latency; the stack sets it (s)
  // The footprint: the Pioneer's bounding box (robots/pioneer3dx: chassis
  // 455 mm long, wheels' outer faces 0.19 m from the centre line).
  double front_m = 0.23;           // front edge ahead of base_link (m)
  double back_m = 0.23;            // rear edge behind base_link (m)
  double footprint_half_width_m = 0.19;  // (m)
  double sweep_margin_m = 0.08;    // map points this near the swept footprint count as hit (m); artificial stair obstacles lie up to several cm beyond the real edge (issue 16: 5 cm let a turn graze the edge)
  double half_width_m = 0.25;      // half the virtual corridor's width: half the robot's plus a margin (m)
  // Stop and turn.
  double turn_rate_radps = 0.6;    // turning on the spot (rad/s)
  double turn_sweep_rad = 0.17453; // the next turn increment checked against the map (rad; 10 deg)
  double stopped_mps = 0.02;       // below this forward speed the robot counts as standing, and may turn (m/s)
  // Back off (the paper's alternative to turning).
  double backoff_speed_mps = 0.1;  // (m/s)
  double backoff_m = 0.15;         // one back-off's length (m)
  int max_backoffs = 2;            // back-offs per obstacle before reporting blocked
  // Freespace steering (behaviour 3).
  double freespace_gain = 0.4;     // rad/s of turn per rad of freespace orientation; kept small (section 5)
  double max_angular_radps = 1.0;  // (rad/s)
};

// Reads a `reactive:` mapping; every field optional and validated (file,
// line, field and the range expected). reaction_s is no field: the stack
// derives it from its periods.
ReactiveConfig load_reactive_config(const config::YamlNode& node);

}  // namespace nav
