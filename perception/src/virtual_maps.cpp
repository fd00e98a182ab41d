#include "perception/virtual_maps.h"

#include <cmath>

namespace perception {
namespace {

// Where the beam from `origin` through `p` crosses the floor plane z = 0
// (p below the floor): the stair's edge (section 4.2, Fig. 4's red cross).
Eigen::Vector3d floor_crossing(const Eigen::Vector3d& origin, const Eigen::Vector3d& p) {
  const double t = origin.z() / (origin.z() - p.z());
  return origin + t * (p - origin);
}

// A beam with no return that should have met the floor within `max_range_m`
// of the mirror: a drop (the void past a floor's edge, a stairwell deeper
// than the scanner's range). `q.p` is where the beam ends at the maximum
// range, below the floor when the beam crossed it. Farther than
// max_range_m, a floor seen at grazing incidence may itself return nothing
// (section 2), so silence there says nothing.
bool is_drop(const ScanPoint& q, const drivers::LaserScan& scan, const Eigen::Vector3d& origin, double max_range_m) {
  if (!q.max_range || q.range_m < scan.range_max_m || !(q.p.z() < 0.0)) return false;  // a too-close reading is no drop
  const double t = origin.z() / (origin.z() - q.p.z());
  return t * q.range_m <= max_range_m;
}

}  // namespace

VirtualMaps::VirtualMaps(const VirtualMapsConfig& config)
    : config_(config), obstacles_(MapType::kObstacle, config.obstacle_map), structure_(MapType::kStructure, config.structure_map) {}

void VirtualMaps::update(const drivers::LaserScan& scan, const drivers::Pose2D& odom) {
  last_shift_ = {};
  if (has_previous_) {
    last_shift_ = pose_shift(previous_odom_, odom);
    obstacles_.transform(last_shift_);
    structure_.transform(last_shift_);
    // The previous scan serves the floor neighbourhood, so it moves too.
    const ShiftTransform move(last_shift_);
    for (auto& q : previous_) {
      const Eigen::Vector2d xy = move.apply(q.p.x(), q.p.y());
      q.p = Eigen::Vector3d(xy.x(), xy.y(), q.p.z());
    }
  }
  project_scan(scan, config_.mount, &beams_, &current_);
  classify_floor(current_, previous_, config_.floor, config_.mount.translation.z(), &classes_);
  // Step 2 before step 3: a point this scan sees again is forgotten, then
  // measured anew by the same scan.
  const ScanVisibility view(scan, config_.mount, has_previous_ ? previous_pitch_rad_ : scan.pitch_rad,
                            config_.expiry.occlusion_margin_m);
  const auto observed = [&view](const MapPoint& p) { return view.observed(p.x_m, p.y_m, p.z_m); };
  obstacles_.expire(observed);
  structure_.expire(observed);
  insert_scan(scan);
  previous_.swap(current_);  // the scan stays readable as last_points()
  previous_odom_ = odom;
  previous_pitch_rad_ = scan.pitch_rad;
  has_previous_ = true;
  ++updates_;
}

void VirtualMaps::insert_scan(const drivers::LaserScan& scan) {
  const Eigen::Vector3d& origin = config_.mount.translation;  // the mirror centre: eq. (3)'s t_s
  for (std::size_t i = 0; i < current_.size(); ++i) {
    const Eigen::Vector3d& p = current_[i].p;
    if (classes_[i] == PointClass::kMaxRange) {
      if (is_drop(current_[i], scan, origin, config_.floor.drop_max_range_m)) obstacles_.insert(floor_crossing(origin, p));
      continue;  // no structure either (section 4.3)
    }
    const double d = std::sqrt(p.x() * p.x() + p.y() * p.y()), theta = std::atan2(p.y(), p.x());
    switch (classes_[i]) {
      case PointClass::kMaxRange:
      case PointClass::kFloor:
        break;
      case PointClass::kObstacle:
        if (p.z() <= config_.corridor.max_height_m) obstacles_.insert(p, d, theta);
        break;
      case PointClass::kBelowFloor:
        obstacles_.insert(floor_crossing(origin, p));
        break;
    }
    structure_.insert(p, d, theta);
  }
}

}  // namespace perception
