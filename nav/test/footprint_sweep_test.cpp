#include "nav/footprint_sweep.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "map_points.h"

namespace nav {
namespace {

using test::add_segment;
using test::map_with;

TEST(FootprintSweep, AnEmptyMapAndAWallAtTheStopDistanceLetTheRobotTurnBothWays) {
  const ReactiveConfig c = test::laid_out_config();
  EXPECT_TRUE(turn_is_safe(map_with({}), c, 1));
  perception::VirtualMap wall = map_with({});
  add_segment(&wall, {c.front_m + c.dto_min_m, -1.0}, {c.front_m + c.dto_min_m, 1.0});
  EXPECT_TRUE(turn_is_safe(wall, c, 1));
  EXPECT_TRUE(turn_is_safe(wall, c, -1));
}

TEST(FootprintSweep, APointTheFrontLeftCornerWouldSweepBlocksTheLeftTurnOnly) {
  const ReactiveConfig c = test::laid_out_config();
  // Just beside the front-left corner (0.23, 0.19): turning left swings the
  // corner into it, turning right swings it away.
  const auto m = map_with({{0.20, 0.24, 0.1}});
  EXPECT_FALSE(turn_is_safe(m, c, 1));
  EXPECT_TRUE(turn_is_safe(m, c, -1));
  // The same point mirrored: the other way round.
  const auto r = map_with({{0.20, -0.24, 0.1}});
  EXPECT_TRUE(turn_is_safe(r, c, 1));
  EXPECT_FALSE(turn_is_safe(r, c, -1));
}

TEST(FootprintSweep, ARearCornerCountsToo) {
  const ReactiveConfig c = test::laid_out_config();
  // Behind-right of the rear-right corner (-0.23, -0.19): a left turn swings it there.
  const auto m = map_with({{-0.20, -0.24, 0.1}});
  EXPECT_FALSE(turn_is_safe(m, c, 1));
  EXPECT_TRUE(turn_is_safe(m, c, -1));
}

// The stair's edge as the map holds it: artificial obstacles on the floor
// along a line (perception, section 4.2).
perception::VirtualMap edge_map(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  perception::VirtualMap m = map_with({});
  add_segment(&m, a, b);
  return m;
}

// A descending edge ahead-right, approached at `approach_deg` to the edge
// line, the nearest footprint corner `gap_m` from it.
struct ObliqueEdge {
  Eigen::Vector2d a, b;  // ends of the edge (base_link)
  ObliqueEdge(const ReactiveConfig& c, double approach_deg, double gap_m) {
    const double n_angle = -(90.0 - approach_deg) * std::numbers::pi / 180.0;  // the edge's normal, away from the robot
    const Eigen::Vector2d n(std::cos(n_angle), std::sin(n_angle)), along(-n.y(), n.x());
    double reach = 0.0;  // the corners' farthest projection on the normal
    for (const auto& q : corners(c)) reach = std::max(reach, q.dot(n));
    a = (reach + gap_m) * n - 2.0 * along;
    b = (reach + gap_m) * n + 2.0 * along;
  }
  static std::array<Eigen::Vector2d, 4> corners(const ReactiveConfig& c) {
    return {{{c.front_m, c.footprint_half_width_m},
             {c.front_m, -c.footprint_half_width_m},
             {-c.back_m, c.footprint_half_width_m},
             {-c.back_m, -c.footprint_half_width_m}}};
  }
  // Signed distance of p from the edge, positive on the robot's side.
  double side(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = (b - a).normalized();
    const double s = d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x());
    const double origin = d.x() * (0.0 - a.y()) - d.y() * (0.0 - a.x());
    return origin > 0 ? s : -s;
  }
};

class ObliqueEdgeAt : public ::testing::TestWithParam<double> {};

TEST_P(ObliqueEdgeAt, NoCornerOfASafeTurnSweepsOverTheEdge) {
  // Whichever turn is called safe, no footprint corner crosses the edge over
  // that increment, checked against the line itself rather than its points
  // (issue 12: the turn swept a corner 10 cm past the edge).
  const ReactiveConfig c = test::laid_out_config();
  const ObliqueEdge edge(c, GetParam(), 0.03);
  perception::VirtualMap m = map_with({});
  add_segment(&m, edge.a, edge.b);
  int safe_turns = 0;
  for (const int direction : {1, -1}) {
    if (!turn_is_safe(m, c, direction)) continue;
    ++safe_turns;
    for (int k = 0; k <= 100; ++k) {
      const double phi = direction * c.turn_sweep_rad * k / 100.0, cs = std::cos(phi), sn = std::sin(phi);
      for (const auto& q : ObliqueEdge::corners(c)) {
        const Eigen::Vector2d turned(cs * q.x() - sn * q.y(), sn * q.x() + cs * q.y());
        EXPECT_GT(edge.side(turned), 0.0) << "direction " << direction << " phi " << phi;
      }
    }
  }
  EXPECT_GE(safe_turns, 1);  // the turn away from the edge stays clear of it (head-on, 3 cm: neither; the robot backs off)
}

INSTANTIATE_TEST_SUITE_P(Angles, ObliqueEdgeAt, ::testing::Values(15.0, 30.0, 45.0, 50.0, 60.0));

TEST(FootprintSweep, AtThirtyDegreesTheTurnTowardTheEdgeIsNotSafe) {
  // The front-right corner 3 cm from an edge met at 30 deg: a right turn
  // swings it 1.4 cm nearer (inside a 2 cm margin), a left turn away.
  const ReactiveConfig c = test::laid_out_config();
  const ObliqueEdge edge(c, 30.0, 0.03);
  perception::VirtualMap m = map_with({});
  add_segment(&m, edge.a, edge.b);
  EXPECT_FALSE(turn_is_safe(m, c, -1));
  EXPECT_TRUE(turn_is_safe(m, c, 1));
}

TEST(FootprintSweep, AnEdgeTheFrontCornerWouldReachBlocksTheTurnTowardIt) {
  const ReactiveConfig c = test::laid_out_config();
  // The edge straight ahead. A 10 deg turn swings one front corner
  // (0.23, +-0.19; 39.6 deg, 0.298 m) to 29.6 deg, i.e. 0.259 m ahead: an
  // edge at 0.27 m is within the margin of that sweep, one at 0.35 m is not.
  const auto far = edge_map({0.35, -1.0}, {0.35, 1.0});
  EXPECT_TRUE(turn_is_safe(far, c, 1));
  EXPECT_TRUE(turn_is_safe(far, c, -1));
  const auto near = edge_map({0.27, -1.0}, {0.27, 1.0});
  EXPECT_FALSE(turn_is_safe(near, c, 1));
  EXPECT_FALSE(turn_is_safe(near, c, -1));
}

TEST(FootprintSweep, PointsInsideTheFootprintAreIgnored) {
  const ReactiveConfig c = test::laid_out_config();
  const auto m = map_with({{0.1, 0.05, 0.1}, {-0.1, -0.1, 0.0}});
  EXPECT_TRUE(turn_is_safe(m, c, 1));
  EXPECT_TRUE(turn_is_safe(m, c, -1));
  EXPECT_TRUE(backoff_is_safe(m, c, c.backoff_m));
}

TEST(FootprintSweep, BackingOffNeedsTheSpaceBehindFree) {
  const ReactiveConfig c = test::laid_out_config();
  EXPECT_TRUE(backoff_is_safe(map_with({}), c, c.backoff_m));
  // A point 10 cm behind the rear edge blocks a 15 cm back-off, not a 5 cm one.
  const auto behind = map_with({{-c.back_m - 0.10, 0.0, 0.1}});
  EXPECT_FALSE(backoff_is_safe(behind, c, 0.15));
  EXPECT_TRUE(backoff_is_safe(behind, c, 0.05));
  // Beside the robot or ahead of it: backing off never meets it.
  EXPECT_TRUE(backoff_is_safe(map_with({{-0.1, 0.3, 0.1}, {0.4, 0.0, 0.1}}), c, 0.15));
  // A stair edge behind (artificial obstacles on the floor) blocks it too.
  EXPECT_FALSE(backoff_is_safe(edge_map({-0.32, -1.0}, {-0.32, 1.0}), c, 0.15));
}

}  // namespace
}  // namespace nav
