#include "nav/freespace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace nav {

double freespace_weight(const perception::MapPoint& p, const ReactiveConfig& c) {
  // (6) f_theta = cos(theta / 1.2) and (7) a sigmoid in the distance whose
  // inflection is dto_max and whose slope is set by dto_min.
  // Deviation from the paper: its maps are 360 deg, its weighting assumes the
  // scanner's 180 deg in front. Behind the robot (|theta| > 108 deg) f_theta
  // turns negative and a near obstacle behind-left would pull the robot left,
  // so the sum stops at +-90 deg (docs/architecture.md, deviations).
  if (std::fabs(p.theta_rad) > std::numbers::pi / 2) return 0.0;
  // f_d from the front, where the thresholds are measured: from base_link
  // (the paper's scanner origin) a point at dto_max would weigh as if it
  // were front_m farther.
  const double from_front = std::hypot(p.x_m - c.front_m, p.y_m);
  const double f_theta = std::cos(p.theta_rad / 1.2);
  const double f_d = 1.0 / (1.0 + std::exp(-(from_front - c.dto_max_m) / std::max(c.dto_min_m, 1e-3)));
  return f_theta * f_d;
}

double freespace_orientation(const perception::VirtualMap& obstacles, const ReactiveConfig& c) {
  // Equation (5).
  double s = 0.0, k = 0.0;
  for (int b = 0; b < obstacles.size(); ++b) {
    const perception::MapPoint& p = obstacles.at(b);
    const double w = freespace_weight(p, c);
    s += std::sin(p.theta_rad) * w;
    k += std::cos(p.theta_rad) * w;
  }
  return std::atan2(s, k);
}

double corridor_clearance(const perception::VirtualMap& obstacles, const ReactiveConfig& c) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < obstacles.size(); ++b) {
    const perception::MapPoint& p = obstacles.at(b);
    if (p.dummy || p.x_m <= 0.0 || std::fabs(p.y_m) > c.half_width_m) continue;
    nearest = std::min(nearest, std::max(0.0, p.x_m - c.front_m));
  }
  return nearest;
}

}  // namespace nav
