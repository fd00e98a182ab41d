#include "mesh_cache.h"

#include "sim/tessellation.h"

namespace render {
namespace {

Soup make_soup(const sim::Geometry& geometry) {
  // The ray caster's own tessellation: renderer and sensors see one surface.
  const sim::Triangles t = sim::tessellate(geometry);
  Soup s;
  s.positions.reserve(9 * t.indices.size());
  s.normals.reserve(9 * t.indices.size());
  for (const auto& tri : t.indices) {
    const Eigen::Vector3f& a = t.vertices[tri[0]];
    const Eigen::Vector3f& b = t.vertices[tri[1]];
    const Eigen::Vector3f& c = t.vertices[tri[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0f)) continue;  // degenerate: draws nothing, has no normal
    const Eigen::Vector3f u = n.normalized();
    for (const Eigen::Vector3f* v : {&a, &b, &c}) {
      s.positions.insert(s.positions.end(), {v->x(), v->y(), v->z()});
      s.normals.insert(s.normals.end(), {u.x(), u.y(), u.z()});
    }
  }
  s.vertices = static_cast<int>(s.positions.size() / 3);
  return s;
}

}  // namespace

const Soup& MeshCache::get(const sim::Geometry& geometry) {
  Key key{&geometry, geometry.index(), 0.0, 0.0, 0.0, nullptr};
  if (const auto* b = std::get_if<sim::Box>(&geometry)) {
    key = {&geometry, geometry.index(), b->size.x(), b->size.y(), b->size.z(), nullptr};
  } else if (const auto* c = std::get_if<sim::Cylinder>(&geometry)) {
    key = {&geometry, geometry.index(), c->radius, c->length, 0.0, nullptr};
  } else if (const auto* sp = std::get_if<sim::Sphere>(&geometry)) {
    key = {&geometry, geometry.index(), sp->radius, 0.0, 0.0, nullptr};
  } else {
    const auto& m = std::get<sim::Mesh>(geometry);
    key = {&geometry, geometry.index(), m.scale.x(), m.scale.y(), m.scale.z(), m.mesh.get()};
  }
  auto it = soups_.find(key);
  if (it == soups_.end()) it = soups_.emplace(key, make_soup(geometry)).first;
  return it->second;
}

}  // namespace render
