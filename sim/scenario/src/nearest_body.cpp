#include "nearest_body.h"

#include <algorithm>
#include <cmath>

namespace sim {

NearestBody::NearestBody(const World& world, const std::vector<std::string>& floors) : world_(world) {
  const std::vector<BodyView> bodies = world.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == world.robot_body_name()) continue;
    if (std::find(floors.begin(), floors.end(), bodies[i].name) != floors.end()) continue;
    candidates_.push_back(i);
  }
}

double NearestBody::clearance() const {
  const Eigen::AlignedBox3d robot = world_.body_bounds(world_.robot_body_name());
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const std::size_t body : candidates_) {
    const Eigen::AlignedBox3d other = world_.body_bounds(body);
    if (robot.exteriorDistance(other) > kReachM) continue;
    const double d = world_.robot_clearance(body);
    if (!(d >= best)) best = d;  // NaN compares false: the first one sets it
  }
  return best;
}

}  // namespace sim
