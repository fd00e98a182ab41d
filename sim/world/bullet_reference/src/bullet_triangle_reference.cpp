#include "sim/bullet_triangle_reference.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>

#include "bullet_conversions.h"
#include "sim/tessellation.h"

namespace sim {

struct BulletTriangleReference::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btBvhTriangleMeshShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::string> names;  // per object

  ~Impl() {
    for (auto& o : objects) world.removeCollisionObject(o.get());
  }
};

BulletTriangleReference::BulletTriangleReference(const World& world, const std::vector<std::string>& excluded)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& body : world.bodies()) {
    if (std::find(excluded.begin(), excluded.end(), body.name) != excluded.end() || body.shapes.empty()) continue;
    // Vertices in the world frame: the snapshot never moves.
    auto mesh = std::make_unique<btTriangleMesh>();
    for (const auto& g : body.shapes) {
      const Triangles t = tessellate(*g.geometry);
      const Eigen::Isometry3d pose = body.pose * g.pose;
      const auto v = [&](std::uint32_t i) { return bt(Eigen::Vector3d(pose * t.vertices[i].cast<double>())); };
      for (const auto& tri : t.indices) mesh->addTriangle(v(tri[0]), v(tri[1]), v(tri[2]));
    }
    auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    impl_->world.addCollisionObject(object.get());
    impl_->names.push_back(body.name);
    impl_->meshes.push_back(std::move(mesh));
    impl_->shapes.push_back(std::move(shape));
    impl_->objects.push_back(std::move(object));
  }
  impl_->world.updateAabbs();
}

BulletTriangleReference::~BulletTriangleReference() = default;

BulletRayHit BulletTriangleReference::ray_test(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                               double max_range_m) const {
  const btVector3 from = bt(origin), to = bt(origin + direction * max_range_m);
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  impl_->world.rayTest(from, to, cb);
  BulletRayHit out;
  if (!cb.hasHit()) return out;
  out.hit = true;
  out.range_m = static_cast<double>(cb.m_closestHitFraction) * max_range_m;
  out.normal = eig(cb.m_hitNormalWorld).normalized();
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    if (impl_->objects[i].get() == cb.m_collisionObject) out.body = impl_->names[i];
  }
  return out;
}

}  // namespace sim
