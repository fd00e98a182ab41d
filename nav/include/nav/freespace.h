#pragma once
#include "nav/reactive_config.h"
#include "perception/virtual_map.h"

namespace nav {

// Equations (5)-(7) (first paper, section 5.1): the freespace orientation
// of an obstacle map (rad), the direction in which the map is farthest free,
// weighted toward straight ahead. Summed over the front half only
// (|theta| <= 90 deg, the scanner's 180 deg, where f_theta = cos(theta/1.2)
// stays positive), with f_d of each point's distance from the robot's front
// (the thresholds' reference point). Dummy bins (nothing seen) count as
// free at the map's range, as the paper's dummies do.
double freespace_orientation(const perception::VirtualMap& obstacles, const ReactiveConfig& config);
// One point's weight in equation (5): f_theta(theta) * f_d(distance from
// the front); 0 behind the robot (|theta| > 90 deg).
double freespace_weight(const perception::MapPoint& point, const ReactiveConfig& config);

// Distance from the robot's front to the nearest obstacle inside the virtual
// corridor ahead (m); infinity when the corridor is free.
double corridor_clearance(const perception::VirtualMap& obstacles, const ReactiveConfig& config);

}  // namespace nav
