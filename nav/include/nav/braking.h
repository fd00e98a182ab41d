#pragma once
#include "nav/area_of_interest.h"
#include "nav/reactive_config.h"

namespace nav {

// Speed-dependent distances (issue 12; the paper's dto_min and dto_max are
// fixed, which at 1.2 m/s leaves no room to brake). At speed v the robot
// travels v * reaction_s before braking begins (a scan, a control period and
// the latency) and v^2 / (2 a_max) while braking.
double stopping_distance_m(const ReactiveConfig& config, double speed_mps);
// dto_min and dto_max grown by the stopping distance (m, from the front).
double stop_distance_m(const ReactiveConfig& config, double speed_mps);
double slow_down_distance_m(const ReactiveConfig& config, double speed_mps);

// The highest speed from which the robot stops within `room_m` (m/s): the
// inverse of stopping_distance_m; 0 for no room.
double speed_to_stop_within(const ReactiveConfig& config, double room_m);

// The highest speed up to `desired_mps` at which the robot can stop, short
// of dto_min, in front of anything the area of interest first shows it:
// an obstacle may first be seen at the AOI's look-ahead (d_min), up to one
// nod after it entered the corridor there, so
//   stop_distance(v) + v * nod_period(v) <= look_ahead(v).
// Found by bisection: the look-ahead itself grows with the speed.
double look_ahead_speed_cap(const ReactiveConfig& config, const AoiConfig& aoi, double desired_mps);

}  // namespace nav
