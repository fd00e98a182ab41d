#include "nav/footprint_sweep.h"

#include <algorithm>
#include <cmath>

namespace nav {
namespace {

// The footprint grown by `margin` holds (x, y) (base_link, m).
bool inside(const ReactiveConfig& c, double x, double y, double margin) {
  return x <= c.front_m + margin && x >= -c.back_m - margin && std::fabs(y) <= c.footprint_half_width_m + margin;
}

}  // namespace

bool turn_is_safe(const perception::VirtualMap& obstacles, const ReactiveConfig& c, int direction) {
  const double reach = std::hypot(std::max(c.front_m, c.back_m), c.footprint_half_width_m) + c.sweep_margin_m;
  // Sampled every half degree: at the corners' radius (0.3 m for the
  // Pioneer) a sample misses at most 1.3 mm, well inside the margin.
  const int samples = std::max(1, static_cast<int>(std::ceil(c.turn_sweep_rad / 0.0087266)));
  const double sign = direction > 0 ? 1.0 : -1.0;
  for (int b = 0; b < obstacles.size(); ++b) {
    const perception::MapPoint& p = obstacles.at(b);
    if (p.dummy || p.d_m > reach || inside(c, p.x_m, p.y_m, 0.0)) continue;
    for (int k = 0; k <= samples; ++k) {
      // Turning the robot by phi moves a fixed point by -phi in base_link.
      const double phi = -sign * c.turn_sweep_rad * k / samples;
      const double cs = std::cos(phi), sn = std::sin(phi);
      if (inside(c, cs * p.x_m - sn * p.y_m, sn * p.x_m + cs * p.y_m, c.sweep_margin_m)) return false;
    }
  }
  return true;
}

bool backoff_is_safe(const perception::VirtualMap& obstacles, const ReactiveConfig& c, double distance_m) {
  const double w = c.footprint_half_width_m + c.sweep_margin_m;
  for (int b = 0; b < obstacles.size(); ++b) {
    const perception::MapPoint& p = obstacles.at(b);
    if (p.dummy) continue;
    if (p.x_m < -c.back_m && p.x_m >= -c.back_m - distance_m - c.sweep_margin_m && std::fabs(p.y_m) <= w) return false;
  }
  return true;
}

}  // namespace nav
