#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <variant>

#include "sim/triangle_mesh.h"

namespace sim {

struct Box {
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // full extents along x, y, z (m)
};
struct Cylinder {
  double radius = 0.5;  // (m)
  double length = 1.0;  // along the shape's z axis, centred (m)
};
struct Sphere {
  double radius = 0.5;  // (m)
};
struct Mesh {
  std::shared_ptr<const TriangleMesh> mesh;           // loaded triangles
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();    // per-axis scale applied to vertices
};
using Geometry = std::variant<Box, Cylinder, Sphere, Mesh>;

// One piece of a body: its geometry placed in the body frame.
struct Shape {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // shape frame in body frame
  Geometry geometry;
  std::string material;  // key into WorldModel::materials (or the robot's own)
};

// Axis-aligned half extents of the geometry in its own frame (m).
Eigen::Vector3d half_extents(const Geometry& geometry);
// Volume of the solid (m^3); meshes use their bounding box.
double volume(const Geometry& geometry);
const char* geometry_name(const Geometry& geometry);

}  // namespace sim
