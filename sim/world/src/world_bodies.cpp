// Bullet bodies from placed shapes, and the grouping of URDF links into the
// bodies that carry them.
#include <algorithm>
#include <cmath>
#include <limits>

#include "world_impl.h"

namespace sim::world_detail {
namespace {

std::unique_ptr<btCollisionShape> make_child(const Geometry& geometry, bool dynamic, Body* body) {
  std::unique_ptr<btCollisionShape> shape;
  if (const auto* b = std::get_if<Box>(&geometry)) {
    shape = std::make_unique<btBoxShape>(bt(b->size / 2.0));
  } else if (const auto* c = std::get_if<Cylinder>(&geometry)) {
    shape = std::make_unique<btCylinderShapeZ>(bt(Eigen::Vector3d(c->radius, c->radius, c->length / 2.0)));
  } else if (const auto* s = std::get_if<Sphere>(&geometry)) {
    shape = std::make_unique<btSphereShape>(static_cast<btScalar>(s->radius));
  } else {
    const auto& m = std::get<Mesh>(geometry);
    const Eigen::Vector3f scale = m.scale.cast<float>();
    if (dynamic) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : m.mesh->vertices) hull->addPoint(btVector3(v.x() * scale.x(), v.y() * scale.y(), v.z() * scale.z()), false);
      hull->recalcLocalAabb();
      shape = std::move(hull);
    } else {
      auto tri = std::make_unique<btTriangleMesh>();
      const auto vertex = [&](std::uint32_t i) {
        const Eigen::Vector3f& v = m.mesh->vertices[i];
        return btVector3(v.x() * scale.x(), v.y() * scale.y(), v.z() * scale.z());
      };
      for (const auto& t : m.mesh->triangles) tri->addTriangle(vertex(t[0]), vertex(t[1]), vertex(t[2]));
      shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
      body->triangles.push_back(std::move(tri));
    }
  }
  shape->setMargin(std::holds_alternative<Mesh>(geometry) ? kHullMargin : kPrimitiveMargin);
  return shape;
}

}  // namespace

std::unique_ptr<Body> make_body(std::string name, const std::vector<PlacedShape>& shapes, const MassProperties& mass,
                                const Eigen::Isometry3d& pose) {
  auto body = std::make_unique<Body>();
  body->name = std::move(name);
  body->shapes = shapes;
  const bool dynamic = mass.mass_kg > 0.0;
  PrincipalFrame principal_frame;
  if (dynamic) {
    principal_frame = principal(mass);
    body->com_in_body = principal_frame.frame;
  }
  body->compound = std::make_unique<btCompoundShape>(true, static_cast<int>(shapes.size()));
  for (const auto& s : shapes) {
    auto child = make_child(*s.geometry, dynamic, body.get());
    body->compound->addChildShape(bt(body->com_in_body.inverse() * s.pose), child.get());
    body->children.push_back(std::move(child));
  }
  const btVector3 inertia = bt(principal_frame.moments.cwiseMax(1e-9));
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(dynamic ? mass.mass_kg : 0.0), nullptr,
                                                body->compound.get(), dynamic ? inertia : btVector3(0, 0, 0));
  info.m_startWorldTransform = bt(pose * body->com_in_body);
  const Material* material = shapes.empty() ? nullptr : shapes.front().material;
  if (material != nullptr) {
    // Bullet keeps one friction per body: the first shape's material governs it.
    info.m_friction = static_cast<btScalar>(material->friction);
    info.m_restitution = static_cast<btScalar>(material->restitution);
  }
  body->rigid = std::make_unique<btRigidBody>(info);
  return body;
}

double lowest_point(const std::vector<PlacedShape>& shapes) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& s : shapes) {
    const Eigen::Matrix3d r = s.pose.linear();
    const double cz = s.pose.translation().z();
    double z = cz;
    if (const auto* b = std::get_if<Box>(s.geometry)) {
      z = cz - r.row(2).cwiseAbs().dot(b->size / 2.0);
    } else if (const auto* c = std::get_if<Cylinder>(s.geometry)) {
      const double az = std::fabs(r(2, 2));
      z = cz - az * c->length / 2.0 - c->radius * std::sqrt(std::max(0.0, 1.0 - az * az));
    } else if (const auto* sp = std::get_if<Sphere>(s.geometry)) {
      z = cz - sp->radius;
    } else {
      const auto& m = std::get<Mesh>(*s.geometry);
      for (const auto& v : m.mesh->vertices) z = std::min(z, (s.pose * v.cast<double>().cwiseProduct(m.scale)).z());
    }
    lowest = std::min(lowest, z);
  }
  return std::isfinite(lowest) ? lowest : 0.0;
}

LinkGroups group_links(const Articulation& a, bool merge_all) {
  LinkGroups g;
  g.group_of_link.assign(a.links.size(), -1);
  g.group_of_link[0] = 0;
  g.root_link_of_group.push_back(0);
  for (const auto& j : a.joints) {  // parents come first
    const auto child = static_cast<std::size_t>(j.child);
    if (merge_all || j.type == JointType::kFixed) {
      g.group_of_link[child] = g.group_of_link[static_cast<std::size_t>(j.parent)];
    } else {
      g.group_of_link[child] = static_cast<int>(g.root_link_of_group.size());
      g.root_link_of_group.push_back(j.child);
    }
  }
  return g;
}

GroupContent gather_group(const Articulation& a, const LinkGroups& groups, int group,
                          const std::vector<Eigen::Isometry3d>& link_poses,
                          const std::function<const Material*(const std::string&)>& material_for) {
  GroupContent out;
  const Eigen::Isometry3d root_inv = link_poses[static_cast<std::size_t>(groups.root_link_of_group[static_cast<std::size_t>(group)])].inverse();
  std::vector<MassProperties> parts;
  for (std::size_t l = 0; l < a.links.size(); ++l) {
    if (groups.group_of_link[l] != group) continue;
    const Link& link = a.links[l];
    const Eigen::Isometry3d in_group = root_inv * link_poses[l];
    for (const auto& c : link.collisions) out.shapes.push_back({in_group * c.pose, &c.geometry, material_for(c.material), static_cast<int>(l)});
    if (link.inertial.mass_kg > 0.0) parts.push_back(transformed(link.inertial, in_group));
  }
  out.mass = combine(parts);
  return out;
}

}  // namespace sim::world_detail
