#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/geometry.h"

namespace sim {

// Triangles of a shape in its own frame, outward-facing (CCW seen from
// outside). Boxes and meshes are exact; cylinders and spheres get enough
// facets that no surface point is farther than `tolerance_m` from the true
// shape (default 0.05 mm, well below any sensor's noise).
struct Triangles {
  std::vector<Eigen::Vector3f> vertices;                // (m)
  std::vector<std::array<std::uint32_t, 3>> indices;    // into vertices
};
Triangles tessellate(const Geometry& geometry, double tolerance_m = 5e-5);

// Facets around a circle of `radius` so the chord error stays within tolerance.
int circle_segments(double radius, double tolerance_m);

}  // namespace sim
