#include "nearest_body.h"

#include <algorithm>
#include <cmath>

namespace sim {

NearestBody::NearestBody(const World& world, const std::vector<std::string>& floors) : world_(world) {
  for (const auto& b : world.bodies()) {
    if (b.name == world.robot_body_name()) continue;
    if (std::find(floors.begin(), floors.end(), b.name) != floors.end()) continue;
    candidates_.push_back(b.name);
  }
}

double NearestBody::clearance() const {
  const Eigen::AlignedBox3d robot = world_.body_bounds(world_.robot_body_name());
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const auto& name : candidates_) {
    const Eigen::AlignedBox3d other = world_.body_bounds(name);
    if (robot.exteriorDistance(other) > kReachM) continue;
    const double d = world_.robot_clearance(name);
    if (!(d >= best)) best = d;  // NaN compares false: the first one sets it
  }
  return best;
}

}  // namespace sim
