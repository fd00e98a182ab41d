#include "nav/freespace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "map_points.h"

namespace nav {
namespace {

using test::map_with;

TEST(Freespace, AnEmptyMapIsFreeAllRoundAndGivesNoBias) {
  EXPECT_NEAR(freespace_orientation(map_with({}), ReactiveConfig{}), 0.0, 1e-9);
}

TEST(Freespace, NearObstaclesOnTheLeftPointTheRobotRight) {
  const ReactiveConfig c;
  perception::VirtualMap m = map_with({});
  for (int deg = 10; deg <= 80; ++deg) {
    const double a = deg * std::numbers::pi / 180.0;
    m.insert({0.4 * std::cos(a), 0.4 * std::sin(a), 0.2});
  }
  const double alpha = freespace_orientation(m, c);
  EXPECT_LT(alpha, 0.0);
  EXPECT_GT(alpha, -std::numbers::pi / 2);
}

TEST(Freespace, AnObstacleBehindLeftDoesNotPullTheRobotLeft) {
  // Over the whole 360 deg, f_theta = cos(theta / 1.2) is negative behind
  // (|theta| > 108 deg): a near obstacle there removed a negative weight and
  // pulled the robot toward it (issue 12). Only the front half counts.
  perception::VirtualMap m = map_with({});
  for (int deg = 120; deg <= 170; ++deg) {
    const double a = deg * std::numbers::pi / 180.0;
    m.insert({0.4 * std::cos(a), 0.4 * std::sin(a), 0.2});
  }
  EXPECT_LE(freespace_orientation(m, ReactiveConfig{}), 1e-9);
}

TEST(Freespace, TheWeightIsZeroBehindAndHalfAtDtoMaxFromTheFront) {
  const ReactiveConfig c;
  perception::MapPoint ahead;
  ahead.x_m = c.front_m + c.dto_max_m;  // dto_max from the front, straight ahead
  ahead.d_m = ahead.x_m;
  ahead.theta_rad = 0.0;
  // f_theta(0) f_d(dto_max) = 1 * 0.5: the sigmoid's inflection sits at the
  // slow-down threshold, measured from the same point (the front).
  EXPECT_NEAR(freespace_weight(ahead, c), 0.5, 1e-12);
  perception::MapPoint behind = ahead;
  behind.x_m = -ahead.x_m;
  behind.theta_rad = std::numbers::pi * 0.9;
  EXPECT_EQ(freespace_weight(behind, c), 0.0);
}

TEST(Freespace, CorridorClearanceIsFromTheFrontInsideTheCorridorOnly) {
  const ReactiveConfig c;
  EXPECT_TRUE(std::isinf(corridor_clearance(map_with({}), c)));
  EXPECT_NEAR(corridor_clearance(map_with({{c.front_m + 0.4, 0.1, 0.1}}), c), 0.4, 1e-12);
  EXPECT_TRUE(std::isinf(corridor_clearance(map_with({{c.front_m + 0.4, c.half_width_m + 0.05, 0.1}}), c)));
  EXPECT_TRUE(std::isinf(corridor_clearance(map_with({{-0.5, 0.0, 0.1}}), c)));
}

}  // namespace
}  // namespace nav
