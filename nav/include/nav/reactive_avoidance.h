#pragma once
#include "config/yaml_node.h"
#include "drivers/velocity_command.h"
#include "perception/virtual_map.h"

namespace nav {

// The three reactive behaviours of the first paper's section 5, on the
// virtual obstacle map.
struct ReactiveConfig {
  double dto_max_m = 0.8;          // slow down when an obstacle in the corridor is nearer than this (m, from the front)
  double dto_min_m = 0.3;          // stop below this (m, from the front)
  double resume_m = 0.55;          // after stopping, turn until the corridor is free this far (m, from the front)
  double front_m = 0.23;           // the robot's front edge ahead of base_link (m)
  double half_width_m = 0.25;      // half the virtual corridor's width: half the robot's plus a margin (m)
  double turn_rate_radps = 0.6;    // turning on the spot (rad/s)
  double freespace_gain = 0.4;     // rad/s of turn per rad of freespace orientation; kept small (section 5)
  double max_angular_radps = 1.0;  // (rad/s)
};
ReactiveConfig load_reactive_config(const config::YamlNode& node);

// Equations (5)-(7): the freespace orientation of an obstacle map (rad), the
// direction in which the map is farthest free, weighted toward straight ahead.
double freespace_orientation(const perception::VirtualMap& obstacles, const ReactiveConfig& config);

// Distance from the robot's front to the nearest obstacle inside the virtual
// corridor ahead (m); infinity when the corridor is free.
double corridor_clearance(const perception::VirtualMap& obstacles, const ReactiveConfig& config);

// Adapts a desired command (from a path follower, or a constant "go
// straight") to the obstacles: slows down in the corridor below dto_max,
// stops below dto_min, then turns on the spot toward free space until the
// corridor clears, and biases the turn rate toward the freespace orientation
// while driving. Stateful: it remembers that it is turning.
class ReactiveAvoidance {
 public:
  explicit ReactiveAvoidance(const ReactiveConfig& config) : config_(config) {}

  drivers::VelocityCommand step(const perception::VirtualMap& obstacles, const drivers::VelocityCommand& desired);
  bool turning() const { return turn_direction_ != 0; }
  double last_clearance_m() const { return clearance_; }

 private:
  ReactiveConfig config_;
  int turn_direction_ = 0;  // +1 left, -1 right, 0 driving
  double clearance_ = 0;
};

}  // namespace nav
