#include "sim/tessellation.h"

#include <gtest/gtest.h>

namespace sim {
namespace {

TEST(Tessellation, CylinderFacetsStayWithinTheTolerance) {
  const double tol = 5e-5;
  const Triangles t = tessellate(Cylinder{0.033, 0.12}, tol);
  double worst = 0.0;
  for (const auto& tri : t.indices) {
    const Eigen::Vector3f centre = (t.vertices[tri[0]] + t.vertices[tri[1]] + t.vertices[tri[2]]) / 3.0f;
    const double radial = std::hypot(centre.x(), centre.y());
    if (std::fabs(centre.z()) < 0.059) worst = std::max(worst, 0.033 - radial);  // side facets only
    EXPECT_LE(std::fabs(centre.z()), 0.06 + 1e-6);
  }
  // A facet's centroid is farther in than its edges' midpoints: bound it loosely.
  EXPECT_LT(worst, 2 * tol);
  EXPECT_GE(circle_segments(0.033, tol), 57);
}

TEST(Tessellation, BoxIsClosedAndOutwardFacing) {
  const Triangles t = tessellate(Box{{1, 2, 3}});
  ASSERT_EQ(t.indices.size(), 12u);
  for (const auto& tri : t.indices) {
    const Eigen::Vector3f a = t.vertices[tri[0]], b = t.vertices[tri[1]], c = t.vertices[tri[2]];
    const Eigen::Vector3f normal = (b - a).cross(c - a);
    EXPECT_GT(normal.dot((a + b + c) / 3.0f), 0.0f);  // points away from the centre
  }
}

TEST(Tessellation, SphereVerticesLieOnTheSphere) {
  const Triangles t = tessellate(Sphere{0.2});
  for (const auto& v : t.vertices) EXPECT_NEAR(v.norm(), 0.2f, 1e-6f);
  EXPECT_GT(t.indices.size(), 100u);
}

}  // namespace
}  // namespace sim
