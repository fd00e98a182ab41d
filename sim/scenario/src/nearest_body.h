#pragma once
// The robot's clearance to whatever is nearest, for the trajectory: what a
// report plots over time, so a reader sees how close a run came to a body
// and when, not only whether it touched.
#include <limits>
#include <string>
#include <vector>

#include "sim/world.h"

namespace sim {

class NearestBody {
 public:
  // Every body but the robot and `floors` is a candidate.
  NearestBody(const World& world, const std::vector<std::string>& floors);

  // The closest distance between the robot's collision shapes and any
  // candidate's (m, by GJK as World::robot_clearance), for the bodies whose
  // bounding boxes lie within kReachM of the robot's; NaN when none does.
  double clearance() const;

  static constexpr double kReachM = 2.0;  // (m): beyond this nothing is near, and the exact distance costs a GJK per body

 private:
  const World& world_;
  std::vector<std::size_t> candidates_;  // indices into world.bodies(): a search by name per body was O(bodies^2) per sample
};

}  // namespace sim
