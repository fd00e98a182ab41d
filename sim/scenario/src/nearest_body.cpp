#include "nearest_body.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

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
  // Nearest boxes first: a body's shapes lie inside its box, so once a box
  // is farther than the best distance so far, no GJK beyond it can beat it.
  std::vector<std::pair<double, std::size_t>> near;
  for (const std::size_t body : candidates_) {
    const double gap = robot.exteriorDistance(world_.body_bounds(body));
    if (gap <= kReachM) near.emplace_back(gap, body);
  }
  std::sort(near.begin(), near.end());
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [gap, body] : near) {
    if (gap > best) break;
    const double d = world_.robot_clearance(body);
    if (!(d >= best)) best = d;  // NaN compares false: the first one sets it
  }
  return best;
}

}  // namespace sim
