#include "perception/scan_visibility.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace perception {
namespace {

// Pitches beyond +-89 deg would meet tan's pole; no servo nods that far.
constexpr double kMaxPitchRad = 89.0 * std::numbers::pi / 180.0;

}  // namespace

ScanVisibility::ScanVisibility(const drivers::LaserScan& scan, const LaserMount& mount, double previous_pitch_rad,
                               double occlusion_margin_m)
    : scan_(&scan), origin_(mount.translation), margin_m_(occlusion_margin_m) {
  const double half_beam = std::fabs(scan.angle_increment_rad) / 2;
  const double low = std::clamp(std::min(previous_pitch_rad, scan.pitch_rad) - half_beam, -kMaxPitchRad, kMaxPitchRad);
  const double high = std::clamp(std::max(previous_pitch_rad, scan.pitch_rad) + half_beam, -kMaxPitchRad, kMaxPitchRad);
  tan_low_ = std::tan(low);
  tan_high_ = std::tan(high);
}

bool ScanVisibility::observed(double x_m, double y_m, double z_m) const {
  const double dx = x_m - origin_.x(), dy = y_m - origin_.y(), dz = z_m - origin_.z();
  // Behind the mirror's plane: no beam of a 180 deg scanner points there.
  if (dx <= 0.0) return false;
  // The elevation test on tangents (pitch in (-90, 90) deg is monotonic in
  // -dz / dx): cheaper than an atan2 for the many points outside the band.
  const double tan_pitch = -dz / dx;
  if (tan_pitch < tan_low_ || tan_pitch > tan_high_) return false;
  const drivers::LaserScan& s = *scan_;
  if (!(s.angle_increment_rad > 0.0)) return false;  // no beam geometry: nothing seen
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (d < s.range_min_m || d >= s.range_max_m) return false;
  // The bearing within the pitched plane (eq. 3: y = d sin(yaw)).
  const double yaw = std::atan2(dy, std::sqrt(dx * dx + dz * dz));
  const long beam = std::lround((yaw - s.angle_min_rad) / s.angle_increment_rad);
  if (beam < 0 || beam >= static_cast<long>(s.ranges_m.size())) return false;
  const double r = s.ranges_m[static_cast<std::size_t>(beam)];
  if (r < s.range_min_m) return false;  // too close to measure: hides whatever is behind
  return r >= s.range_max_m || r + margin_m_ >= d;
}

}  // namespace perception
