// What the World answers about itself: its bodies and shapes, Bullet's ray
// test, and the robot's contacts, clearance and footprint.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "world_impl.h"

namespace sim {

using world_detail::Body;

namespace {

// GJK distance of two convex shapes (m, negative when they overlap).
double convex_distance(const btConvexShape* a, const btTransform& ta, const btConvexShape* b, const btTransform& tb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver penetration;
  btGjkPairDetector gjk(a, b, &simplex, &penetration);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  return out.m_hasResult ? static_cast<double>(out.m_distance) : 0.0;
}

Eigen::AlignedBox3d bounds_of(const Body& b) {
  btVector3 lo, hi;
  b.rigid->getCollisionShape()->getAabb(b.rigid->getWorldTransform(), lo, hi);
  return {eig(lo), eig(hi)};
}

// The closest distance between the robot's collision shapes and `other`'s.
double clearance_between(const Body& robot, const Body& other) {
  const btCompoundShape& ra = *robot.compound;
  const btCompoundShape& ob = *other.compound;
  const btTransform& wa = robot.rigid->getWorldTransform();
  const btTransform& wb = other.rigid->getWorldTransform();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < ra.getNumChildShapes(); ++i) {
    const auto* ca = dynamic_cast<const btConvexShape*>(ra.getChildShape(i));
    if (ca == nullptr) continue;  // the robot's shapes are primitives and hulls
    const btTransform ta = wa * ra.getChildTransform(i);
    for (int j = 0; j < ob.getNumChildShapes(); ++j) {
      const btTransform tb = wb * ob.getChildTransform(j);
      if (const auto* cb = dynamic_cast<const btConvexShape*>(ob.getChildShape(j))) {
        best = std::min(best, convex_distance(ca, ta, cb, tb));
      } else {
        // A static triangle mesh: its bounding box stands in (a lower bound).
        btVector3 lo, hi;
        ob.getChildShape(j)->getAabb(tb, lo, hi);
        const btBoxShape box((hi - lo) / 2);
        btTransform centre = btTransform::getIdentity();
        centre.setOrigin((lo + hi) / 2);
        best = std::min(best, convex_distance(ca, ta, &box, centre));
      }
    }
  }
  return std::max(0.0, best);
}

}  // namespace

std::vector<std::string> World::body_names() const {
  std::vector<std::string> out;
  for (const auto& b : impl_->bodies) out.push_back(b->name);
  return out;
}

BodyState World::body_state(const std::string& name) const {
  for (const auto& b : impl_->bodies) {
    if (b->name == name) return impl_->state_of(*b);
  }
  throw std::invalid_argument("no body named '" + name + "'");
}

std::vector<PlacedGeometry> World::shapes() const {
  std::vector<PlacedGeometry> out;
  for (const auto& b : impl_->bodies) {
    const Eigen::Isometry3d pose = b->body_pose();
    for (const auto& s : b->shapes) out.push_back({b->name, pose * s.pose, s.geometry, s.material});
  }
  return out;
}

std::vector<BodyView> World::bodies() const {
  std::vector<BodyView> out;
  for (const auto& b : impl_->bodies) {
    BodyView view{b->name, b->rigid->isStaticObject(), b->body_pose(), {}};
    for (const auto& s : b->shapes) view.shapes.push_back({b->name, s.pose, s.geometry, s.material});
    out.push_back(std::move(view));
  }
  return out;
}

std::vector<Eigen::Isometry3d> World::body_poses() const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(impl_->bodies.size());
  for (const auto& b : impl_->bodies) out.push_back(b->body_pose());
  return out;
}

Eigen::Isometry3d World::body_pose(std::size_t index) const { return impl_->bodies.at(index)->body_pose(); }

bool World::body_awake(std::size_t index) const {
  const auto& b = *impl_->bodies.at(index);
  return !impl_->dormant(index) && b.rigid != nullptr && b.rigid->isActive();
}

BulletRayHit World::bullet_ray_test(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m,
                                    bool include_robot) const {
  // Closest hit, optionally ignoring the robot that carries the sensor.
  struct Callback : btCollisionWorld::ClosestRayResultCallback {
    Callback(const btVector3& from, const btVector3& to, const btCollisionObject* skip)
        : ClosestRayResultCallback(from, to), skip_(skip) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      return proxy->m_clientObject != skip_ && ClosestRayResultCallback::needsCollision(proxy);
    }
    const btCollisionObject* skip_;
  };
  const btVector3 from = bt(origin), to = bt(origin + direction * max_range_m);
  const btCollisionObject* skip = include_robot || !impl_->robot_body ? nullptr : impl_->robot_body->rigid.get();
  Callback cb(from, to, skip);
  impl_->dynamics->rayTest(from, to, cb);
  impl_->ray_test_dormant(from, to, &cb);
  BulletRayHit out;
  if (!cb.hasHit()) return out;
  out.hit = true;
  out.range_m = static_cast<double>(cb.m_closestHitFraction) * max_range_m;
  out.normal = eig(cb.m_hitNormalWorld).normalized();
  for (const auto& b : impl_->bodies) {
    if (b->rigid.get() == cb.m_collisionObject) out.body = b->name;
  }
  return out;
}

std::vector<std::string> World::robot_contacts() const {
  if (!has_robot()) return {};
  const btRigidBody* robot = impl_->robot_body->rigid.get();
  std::vector<const btCollisionObject*> touching;
  const int n = impl_->dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = impl_->dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* other = m->getBody0() == robot ? m->getBody1() : m->getBody1() == robot ? m->getBody0() : nullptr;
    if (other == nullptr) continue;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      if (m->getContactPoint(p).getDistance() <= 0.001f) {
        touching.push_back(other);
        break;
      }
    }
  }
  std::vector<std::string> out;
  for (const auto& b : impl_->bodies) {
    if (std::find(touching.begin(), touching.end(), b->rigid.get()) != touching.end()) out.push_back(b->name);
  }
  return out;
}

Eigen::AlignedBox3d World::body_bounds(const std::string& name) const { return bounds_of(*impl_->find_body(name)); }

Eigen::AlignedBox3d World::body_bounds(std::size_t index) const { return bounds_of(*impl_->bodies.at(index)); }

double World::robot_clearance(const std::string& body) const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  return clearance_between(*impl_->robot_body, *impl_->find_body(body));
}

double World::robot_clearance(std::size_t index) const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  return clearance_between(*impl_->robot_body, *impl_->bodies.at(index));
}

std::array<Eigen::Vector2d, 4> World::robot_footprint() const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  Eigen::AlignedBox3d box;
  for (const auto& s : impl_->robot_body->shapes) {
    const Eigen::Vector3d h = half_extents(*s.geometry);
    for (int c = 0; c < 8; ++c) {
      box.extend(s.pose * Eigen::Vector3d((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z()));
    }
  }
  const Eigen::Isometry3d pose = robot_state().pose;
  const auto corner = [&](double x, double y) {
    const Eigen::Vector3d p = pose * Eigen::Vector3d(x, y, 0.0);
    return Eigen::Vector2d(p.x(), p.y());
  };
  return {corner(box.max().x(), box.max().y()), corner(box.min().x(), box.max().y()), corner(box.min().x(), box.min().y()),
          corner(box.max().x(), box.min().y())};
}

}  // namespace sim
