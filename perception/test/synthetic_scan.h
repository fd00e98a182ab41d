#pragma once
// Pitched scans of an analytic scene for the maps' tests: the LMS geometry
// (181 beams over 180 deg, 8 m) over a flat floor at z = 0, seen from the
// default mount (eq. 3's t_s).
#include <cmath>
#include <numbers>

#include "drivers/laser_scan.h"
#include "perception/laser_projection.h"

namespace perception::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

// Beam i's yaw (rad).
inline double beam_yaw(const drivers::LaserScan& s, std::size_t i) { return s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad; }

// The range at which beam `yaw` of a scan pitched by `pitch` meets the floor,
// or the maximum range when it does not within it (m).
inline double floor_range(double pitch_rad, double yaw_rad, double range_max_m = 8.0) {
  const double down = std::sin(pitch_rad) * std::cos(yaw_rad);  // eq. (3): z = -sin(pitch) x
  if (down <= 0.0) return range_max_m;
  const double r = LaserMount{}.translation.z() / down;
  return r < range_max_m ? r : range_max_m;
}

// A scan at `pitch` that sees only the floor (or nothing where it would
// meet it beyond the range).
inline drivers::LaserScan floor_scan(double pitch_rad, drivers::TimeNs stamp_ns = 0) {
  drivers::LaserScan s;
  s.stamp_ns = stamp_ns;
  s.angle_min_rad = -std::numbers::pi / 2;
  s.angle_increment_rad = kDeg;
  s.time_increment_ns = 37'000;
  s.scan_time_ns = 13'320'000;
  s.range_min_m = 0.05;
  s.range_max_m = 8.0;
  s.pitch_rad = pitch_rad;
  for (int i = 0; i < 181; ++i) {
    s.ranges_m.push_back(static_cast<float>(floor_range(pitch_rad, s.angle_min_rad + i * kDeg)));
  }
  return s;
}

// The beam of `s` nearest to `yaw` (rad).
inline std::size_t beam_at(const drivers::LaserScan& s, double yaw_rad) {
  return static_cast<std::size_t>(std::lround((yaw_rad - s.angle_min_rad) / s.angle_increment_rad));
}

// The base_link point a beam at (yaw, pitch) reaches at `range` (eq. 3).
inline Eigen::Vector3d along_beam(double range_m, double yaw_rad, double pitch_rad) {
  const double x = range_m * std::cos(yaw_rad), y = range_m * std::sin(yaw_rad);
  return Eigen::Vector3d(std::cos(pitch_rad) * x, y, -std::sin(pitch_rad) * x) + LaserMount{}.translation;
}

}  // namespace perception::test
