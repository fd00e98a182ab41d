#pragma once
#include <cmath>
#include <numbers>

namespace nav {

// An angle in [-pi, pi) (rad).
inline double wrap_angle(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

}  // namespace nav
