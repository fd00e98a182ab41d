#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "sim/geometry.h"

namespace sim {

// Mass, centre of mass and inertia of a rigid part, in some reference frame.
struct MassProperties {
  double mass_kg = 0.0;                                      // (kg)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             // centre of mass (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // about the com, reference axes (kg m^2)
};

// A solid of uniform density filling `geometry` placed at `pose`.
MassProperties solid(const Geometry& geometry, const Eigen::Isometry3d& pose, double mass_kg);
// Parts rigidly joined: total mass, joint com, inertia by the parallel axis theorem.
MassProperties combine(const std::vector<MassProperties>& parts);
// The same parts, moved by `transform` into another frame.
MassProperties transformed(const MassProperties& part, const Eigen::Isometry3d& transform);

// Principal axes: the frame at the com whose axes diagonalise the inertia,
// and the moments about them (kg m^2). Physics engines want bodies this way.
struct PrincipalFrame {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // in the reference frame
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();         // (kg m^2)
};
PrincipalFrame principal(const MassProperties& part);

}  // namespace sim
