#pragma once
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

namespace sim {

// The one place Bullet (float) and Eigen (double) values cross. Every world
// file and the Bullet triangle reference use these, so a pose or a vector
// converts to the same bits wherever it is converted.

inline btVector3 bt(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}

inline btTransform bt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     bt(t.translation()));
}

inline Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// The rotation is renormalised: Bullet's float quaternion drifts off unit length.
inline Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = eig(t.getOrigin());
  return out;
}

}  // namespace sim
