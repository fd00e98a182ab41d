#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/world.h"

namespace sim {

// Plain Bullet rayTest over the triangles nodsim's RayCaster uses: a snapshot
// of the world's shapes, one btBvhTriangleMeshShape per body, in a collision
// world of its own. Bullet's triangle ray test is exact to float precision,
// so this is the reference the caster is checked against. (Bullet's rayTest
// on its convex primitives, World::bullet_ray_test, converges only to
// centimetres at grazing incidence; bench_raycast reports by how much.)
class BulletTriangleReference {
 public:
  BulletTriangleReference(const World& world, const std::vector<std::string>& excluded);
  ~BulletTriangleReference();
  BulletTriangleReference(const BulletTriangleReference&) = delete;
  BulletTriangleReference& operator=(const BulletTriangleReference&) = delete;

  BulletRayHit ray_test(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
