#pragma once
// Leaving the world (issue 12): a body that falls more than a set depth below
// the world's lowest floor has left it; the run ends there rather than
// simulating a fall that goes on for as long as the run lasts.
#include <optional>
#include <string>
#include <vector>

#include "sim/world.h"
#include "sim/world_model.h"

namespace sim {

// The lowest floor of a world: the lowest top of any static shape (a floor
// slab, a stair's bottom step, a lower floor), or the robot's start floor
// when that is lower (m).
double lowest_floor_z(const WorldModel& world, double start_floor_z_m);

// A body found below the limit.
struct BodyExit {
  std::string body;
  bool is_robot = false;
  double z_m = 0.0;  // its frame's height then (world, m); base_link for the robot
};

// Watches every body that can move (the robot first) against
// lowest floor - depth. Reads the world only.
class OutOfWorldWatch {
 public:
  OutOfWorldWatch(const World& world, double lowest_floor_z_m, double depth_m);
  // The first body below the limit now (the robot before the others, the
  // others in creation order); nothing when none is.
  std::optional<BodyExit> check();
  // "the robot fell out of the world at t = 3.210 s, z = -1.020 m (more than 1.000 m below the lowest floor, z = 0.000 m)"
  std::string describe(const BodyExit& exit, drivers::TimeNs now_ns) const;

 private:
  const World& world_;
  double floor_z_m_;
  double depth_m_;
  std::vector<std::size_t> moving_;  // indices into world.bodies() of the bodies with mass, the robot excluded
  std::vector<std::string> names_;   // their names, in the same order
  std::vector<bool> awake_;          // and whether each was awake at the last check
};

}  // namespace sim
