// The plane geometry behind never_enters, never_crosses and
// stops_before_edge: a footprint meets a region or a segment through its
// edges too, not only through its corners.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../src/planar_geometry.h"

namespace sim::planar {
namespace {

using ::testing::HasSubstr;
using V = Eigen::Vector2d;

constexpr double kDeg = std::numbers::pi / 180.0;

// The Pioneer's footprint at the origin, heading +x (front 0.227 m, half width 0.19 m).
Polygon footprint() { return {{0.227, 0.19}, {-0.228, 0.19}, {-0.228, -0.19}, {0.227, -0.19}}; }

TEST(PlanarGeometry, SegmentsMeetWhenTheyCrossOrTouch) {
  EXPECT_TRUE(segments_meet({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_TRUE(segments_meet({0, 0}, {1, 0}, {1, 0}, {2, 5}));      // end on end
  EXPECT_TRUE(segments_meet({0, 0}, {2, 0}, {1, 0}, {3, 0}));      // collinear overlap
  EXPECT_FALSE(segments_meet({0, 0}, {1, 0}, {1.01, 0}, {2, 0}));  // collinear, apart
  EXPECT_FALSE(segments_meet({0, 0}, {1, 0}, {0, 0.1}, {1, 0.2}));
}

TEST(PlanarGeometry, ContainsHandlesNonConvexPolygonsAndTheirBoundary) {
  const Polygon l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // an L
  EXPECT_TRUE(contains(l, {0.5, 1.5}));
  EXPECT_TRUE(contains(l, {1.5, 0.5}));
  EXPECT_FALSE(contains(l, {1.5, 1.5}));  // the notch
  EXPECT_TRUE(contains(l, {1.0, 1.5}));   // on an edge
  EXPECT_TRUE(contains(l, {2.0, 1.0}));   // on a vertex
}

// A strip 2 cm wide across the front edge, between the two front corners:
// no footprint corner is in it and none of its corners is in the footprint
// (it is longer than the footprint is wide), yet they overlap.
TEST(PlanarGeometry, AThinRegionBetweenTwoCornersMeetsTheFootprint) {
  const Polygon strip = {{0.1, -0.5}, {0.12, -0.5}, {0.12, 0.5}, {0.1, 0.5}};
  for (const auto& corner : footprint()) EXPECT_FALSE(contains(strip, corner));
  for (const auto& corner : strip) EXPECT_FALSE(contains(footprint(), corner));
  EXPECT_TRUE(polygons_meet(footprint(), strip));
  EXPECT_TRUE(polygons_meet(strip, footprint()));
}

TEST(PlanarGeometry, PolygonsMeetWhenOneIsInsideTheOther) {
  const Polygon tiny = oriented_box({0.0, 0.0}, {0.05, 0.05}, 0.3);
  EXPECT_TRUE(polygons_meet(footprint(), tiny));
  EXPECT_TRUE(polygons_meet(tiny, footprint()));
  EXPECT_FALSE(polygons_meet(footprint(), oriented_box({1.0, 0.0}, {0.05, 0.05}, 0.3)));
}

// A segment whose end pokes into the footprint across its front edge, the
// segment at 15, 45 and 60 degrees to the heading: no corner is across the
// segment's line, the front edge meets it.
TEST(PlanarGeometry, ASegmentEndBetweenTwoCornersMeetsTheFootprintAtAnyAngle) {
  for (const double deg : {15.0, 45.0, 60.0}) {
    SCOPED_TRACE(deg);
    const V end(0.2, 0.02);  // just inside the front edge, between the front corners
    const V far = end + 2.0 * V(std::cos(deg * kDeg), std::sin(deg * kDeg));
    EXPECT_TRUE(polygon_meets_segment(footprint(), end, far));
    const V short_of(0.25, 0.02);  // 2.3 cm ahead of the front edge
    EXPECT_FALSE(polygon_meets_segment(footprint(), short_of, short_of + 2.0 * V(std::cos(deg * kDeg), std::sin(deg * kDeg))));
  }
}

TEST(PlanarGeometry, ASegmentWhollyInsideTheFootprintMeetsIt) {
  EXPECT_TRUE(polygon_meets_segment(footprint(), {-0.05, 0.0}, {0.05, 0.01}));
}

TEST(PlanarGeometry, SimplicityNamesWhatIsWrong) {
  EXPECT_EQ(simplicity_problem(Polygon{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), "");
  EXPECT_EQ(simplicity_problem(footprint()), "");
  EXPECT_THAT(simplicity_problem(Polygon{{0, 0}, {1, 0}}), HasSubstr("at least 3 points"));
  EXPECT_THAT(simplicity_problem(Polygon{{0, 0}, {1, 1}, {1, 0}, {0, 1}}), HasSubstr("edges 0 and 2 cross"));  // a bow tie
  EXPECT_THAT(simplicity_problem(Polygon{{0, 0}, {1, 0}, {1, 0}, {0, 1}}), HasSubstr("no two equal points in a row"));
  EXPECT_THAT(simplicity_problem(Polygon{{0, 0}, {1, 0}, {2, 0}}), HasSubstr("fold back"));  // on a line: no area
  EXPECT_THAT(simplicity_problem(Polygon{{0, 0}, {2, 0}, {1, 0}, {1, 1}}), HasSubstr("fold back"));
  // A vertex touching another edge splits the polygon in two.
  EXPECT_THAT(simplicity_problem(Polygon{{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}), HasSubstr("cross or touch"));
}

TEST(PlanarGeometry, AnOrientedBoxIsTurnedAboutItsCentre) {
  const Polygon b = oriented_box({1.0, 2.0}, {2.0, 1.0}, 90.0 * kDeg);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_TRUE(contains(b, {1.0, 2.9}));   // 2 m long along +y now
  EXPECT_FALSE(contains(b, {1.9, 2.0}));  // 1 m wide along x
  EXPECT_TRUE(contains(b, {1.4, 2.0}));
}

}  // namespace
}  // namespace sim::planar
