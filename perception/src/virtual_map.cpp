#include "perception/virtual_map.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace perception {

PoseShift pose_shift(const drivers::Pose2D& previous, const drivers::Pose2D& current) {
  // The previous base frame seen from the current one, its yaw wrapped.
  const drivers::Pose2D d = drivers::relative(current, previous);
  return {d.x_m, d.y_m, drivers::angle_diff(previous.yaw_rad, current.yaw_rad)};
}

VirtualMap::VirtualMap(MapType type, const MapConfig& config)
    : type_(type),
      config_(config),
      half_aperture_rad_(config.aperture_rad / 2),
      full_circle_(config.aperture_rad >= 2 * std::numbers::pi - 1e-9) {
  const double n = config.aperture_rad / config.resolution_rad;
  if (!(config.resolution_rad > 0) || !(config.aperture_rad > 0) || config.aperture_rad > 2 * std::numbers::pi + 1e-9 ||
      n > 100000) {
    throw std::invalid_argument("VirtualMap: aperture must be in (0, 360] deg with a positive resolution");
  }
  points_.resize(static_cast<std::size_t>(std::lround(n)));
  dummies_.resize(points_.size());
  for (int b = 0; b < size(); ++b) dummies_[static_cast<std::size_t>(b)] = dummy(b);
  clear();
}

MapPoint VirtualMap::dummy(int bin) const {
  MapPoint p;
  p.theta_rad = bin_angle(bin);
  p.d_m = type_ == MapType::kObstacle ? config_.max_range_m : 0.0;
  p.x_m = p.d_m * std::cos(p.theta_rad);
  p.y_m = p.d_m * std::sin(p.theta_rad);
  return p;
}

void VirtualMap::clear() { points_ = dummies_; }

double VirtualMap::bin_angle(int bin) const {
  return -config_.aperture_rad / 2 + (bin + 0.5) * config_.resolution_rad;
}

void VirtualMap::insert(const Eigen::Vector3d& p) { insert(p, std::sqrt(p.x() * p.x() + p.y() * p.y()), std::atan2(p.y(), p.x())); }

void VirtualMap::insert(const Eigen::Vector3d& p, double d, double theta) {
  const int b = bin_of(theta);
  if (b < 0) return;
  MapPoint& slot = points_[static_cast<std::size_t>(b)];
  if (!slot.dummy && !better(d, slot.d_m)) return;
  if (slot.dummy && type_ == MapType::kObstacle && d > config_.max_range_m) return;
  slot = MapPoint{p.x(), p.y(), p.z(), d, theta, 0, false};
}

void VirtualMap::transform(const PoseShift& shift) {
  if (shift.is_zero()) return;  // standing still: steps 1 and 2 are skipped (section 4.4)
  scratch_ = dummies_;
  const ShiftTransform move(shift);
  for (const MapPoint& p : points_) {
    if (p.dummy) continue;
    MapPoint q = p;
    const Eigen::Vector2d xy = move.apply(p.x_m, p.y_m);  // equation (4)
    q.x_m = xy.x();
    q.y_m = xy.y();
    q.d_m = std::sqrt(q.x_m * q.x_m + q.y_m * q.y_m);  // not std::hypot: metres need no overflow guard, and it is slow
    if (q.d_m > config_.max_range_m) continue;
    q.theta_rad = std::atan2(q.y_m, q.x_m);
    ++q.transformations;
    const int b = bin_of_wrapped(q.theta_rad);  // atan2's range
    if (b < 0) continue;
    MapPoint& slot = scratch_[static_cast<std::size_t>(b)];
    if (slot.dummy || better(q.d_m, slot.d_m)) slot = q;
  }
  points_.swap(scratch_);
}

int VirtualMap::measured() const {
  int n = 0;
  for (const auto& p : points_) n += !p.dummy;
  return n;
}

drivers::LaserScan VirtualMap::as_scan(drivers::TimeNs stamp_ns) const {
  drivers::LaserScan scan;
  scan.stamp_ns = stamp_ns;
  scan.frame = "base_link";
  scan.angle_min_rad = bin_angle(0);
  scan.angle_increment_rad = config_.resolution_rad;
  scan.range_min_m = 0.01;  // a structure map's 0 m dummies read as invalid
  scan.range_max_m = config_.max_range_m;
  scan.ranges_m.reserve(points_.size());
  for (const auto& p : points_) scan.ranges_m.push_back(static_cast<float>(p.d_m));
  return scan;
}

}  // namespace perception
