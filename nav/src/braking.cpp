#include "nav/braking.h"

#include <algorithm>
#include <cmath>

namespace nav {

double stopping_distance_m(const ReactiveConfig& c, double v) {
  v = std::max(0.0, v);
  return v * c.reaction_s + v * v / (2.0 * c.a_max_mps2);
}

double stop_distance_m(const ReactiveConfig& c, double v) { return c.dto_min_m + stopping_distance_m(c, v); }

double slow_down_distance_m(const ReactiveConfig& c, double v) { return c.dto_max_m + stopping_distance_m(c, v); }

double speed_to_stop_within(const ReactiveConfig& c, double room_m) {
  if (!(room_m > 0.0)) return 0.0;
  // v T + v^2 / (2 a) = room, the positive root.
  const double a = c.a_max_mps2, t = c.reaction_s;
  return a * (std::sqrt(t * t + 2.0 * room_m / a) - t);
}

double look_ahead_speed_cap(const ReactiveConfig& c, const AoiConfig& aoi, double desired_mps) {
  const auto fits = [&](double v) { return stop_distance_m(c, v) + v * aoi_nod_period_s(aoi, v) <= aoi_look_ahead_m(aoi, v); };
  if (desired_mps <= 0.0 || fits(desired_mps)) return std::max(0.0, desired_mps);
  double lo = 0.0, hi = desired_mps;  // fits(lo) holds whenever look_ahead(0) > dto_min
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace nav
