#include "perception/virtual_maps.h"

#include <cmath>

namespace perception {

VirtualMaps::VirtualMaps(const VirtualMapsConfig& config)
    : config_(config), obstacles_(MapType::kObstacle, config.obstacle_map), structure_(MapType::kStructure, config.structure_map) {}

void VirtualMaps::update(const drivers::LaserScan& scan, const drivers::Pose2D& odom) {
  if (has_previous_) {
    const PoseShift shift = pose_shift(previous_odom_, odom);
    obstacles_.transform(shift);
    structure_.transform(shift);
    // The previous scan serves the floor neighbourhood, so it moves too.
    const ShiftTransform move(shift);
    for (auto& q : previous_) {
      const Eigen::Vector2d xy = move.apply(q.p.x(), q.p.y());
      q.p = Eigen::Vector3d(xy.x(), xy.y(), q.p.z());
    }
  }
  project_scan(scan, config_.mount, &beams_, &current_);
  classify_floor(current_, previous_, config_.floor, &classes_);
  const Eigen::Vector3d& origin = config_.mount.translation;  // the mirror centre: eq. (3)'s t_s
  for (std::size_t i = 0; i < current_.size(); ++i) {
    const Eigen::Vector3d& p = current_[i].p;
    if (classes_[i] == PointClass::kMaxRange) continue;
    const double d = std::sqrt(p.x() * p.x() + p.y() * p.y()), theta = std::atan2(p.y(), p.x());
    switch (classes_[i]) {
      case PointClass::kMaxRange:
      case PointClass::kFloor:
        break;
      case PointClass::kObstacle:
        if (p.z() <= config_.corridor.max_height_m) obstacles_.insert(p, d, theta);
        break;
      case PointClass::kBelowFloor: {
        // Where the beam crossed the floor plane: the stair's edge (section 4.2, Fig. 4's red cross).
        const double t = origin.z() / (origin.z() - p.z());
        obstacles_.insert(origin + t * (p - origin));
        break;
      }
    }
    structure_.insert(p, d, theta);
  }
  previous_.swap(current_);  // the scan stays readable as last_points()
  previous_odom_ = odom;
  has_previous_ = true;
}

}  // namespace perception
