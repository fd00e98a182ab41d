#pragma once
#include "nav/reactive_config.h"
#include "perception/virtual_map.h"

namespace nav {

// Motions on the spot checked against the obstacle map, artificial stair
// obstacles included, before the behaviours command them (issue 12: a turn
// must not sweep a footprint corner over a descending edge). The footprint
// is the rectangle front_m x back_m x footprint_half_width_m around
// base_link; a map point within sweep_margin_m of the area it sweeps blocks
// the motion. Points inside the footprint as it stands are ignored: the
// robot's body is there, so they are stale or noise, and counting them
// would block every motion for good.

// The footprint rotated on the spot by up to turn_sweep_rad, to the left
// (direction > 0) or to the right, holds no map point.
bool turn_is_safe(const perception::VirtualMap& obstacles, const ReactiveConfig& config, int direction);

// The footprint moved straight back by `distance_m` holds no map point:
// the map shows the space behind free (the obstacle map keeps, all round,
// what the scanner saw while the robot faced that way).
bool backoff_is_safe(const perception::VirtualMap& obstacles, const ReactiveConfig& config, double distance_m);

}  // namespace nav
