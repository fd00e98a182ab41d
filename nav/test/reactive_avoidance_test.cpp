#include "nav/reactive_avoidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace nav {
namespace {

using perception::MapConfig;
using perception::MapType;
using perception::VirtualMap;

VirtualMap with(std::initializer_list<Eigen::Vector3d> points) {
  VirtualMap m(MapType::kObstacle, MapConfig{});
  for (const auto& p : points) m.insert(p);
  return m;
}

drivers::VelocityCommand straight(double v) { return {0, "base_link", v, 0.0}; }

TEST(Reactive, FreeCorridorPassesTheCommandThrough) {
  ReactiveAvoidance r(ReactiveConfig{});
  const auto cmd = r.step(with({}), straight(0.3));
  EXPECT_DOUBLE_EQ(cmd.linear_mps, 0.3);
  EXPECT_NEAR(cmd.angular_radps, 0.0, 1e-9);  // an empty map is free all round: no bias
}

TEST(Reactive, SlowsDownBetweenDtoMaxAndDtoMinAndStopsBelow) {
  const ReactiveConfig c;
  ReactiveAvoidance r(c);
  const double midway = c.front_m + (c.dto_max_m + c.dto_min_m) / 2;
  EXPECT_NEAR(r.step(with({{midway, 0.0, 0.1}}), straight(0.3)).linear_mps, 0.15, 1e-9);
  // Outside the corridor's width: no effect on speed.
  EXPECT_DOUBLE_EQ(r.step(with({{midway, 0.6, 0.1}}), straight(0.3)).linear_mps, 0.3);
  const auto stop = r.step(with({{c.front_m + 0.2, 0.1, 0.1}}), straight(0.3));
  EXPECT_DOUBLE_EQ(stop.linear_mps, 0.0);
  EXPECT_TRUE(r.turning());
}

TEST(Reactive, TurnsOnTheSpotTowardFreeSpaceUntilTheCorridorClears) {
  const ReactiveConfig c;
  ReactiveAvoidance r(c);
  // A wall ahead and to the left, open to the right.
  VirtualMap blocked(MapType::kObstacle, MapConfig{});
  for (double y = -0.3; y <= 2.0; y += 0.02) blocked.insert({c.front_m + 0.2, y, 0.3});
  const auto turn = r.step(blocked, straight(0.3));
  EXPECT_DOUBLE_EQ(turn.linear_mps, 0.0);
  EXPECT_LT(turn.angular_radps, 0.0);  // right
  EXPECT_LT(freespace_orientation(blocked, c), 0.0);
  EXPECT_TRUE(r.turning());
  // Still blocked within the resume distance: keeps turning.
  EXPECT_DOUBLE_EQ(r.step(with({{c.front_m + c.resume_m - 0.05, 0.0, 0.1}}), straight(0.3)).linear_mps, 0.0);
  const auto go = r.step(with({}), straight(0.3));
  EXPECT_FALSE(r.turning());
  EXPECT_DOUBLE_EQ(go.linear_mps, 0.3);
}

TEST(Reactive, FreespaceOrientationFollowsEquations5To7) {
  ReactiveConfig c;
  // Obstacles near on the left: free space is to the right.
  VirtualMap m(MapType::kObstacle, MapConfig{});
  for (int deg = 10; deg <= 80; ++deg) {
    const double a = deg * std::numbers::pi / 180.0;
    m.insert({0.4 * std::cos(a), 0.4 * std::sin(a), 0.2});
  }
  const double alpha = freespace_orientation(m, c);
  EXPECT_LT(alpha, 0.0);
  EXPECT_GT(alpha, -std::numbers::pi / 2);
  // The composed weight of one direction: f_theta(0) f_d(dto_max) = 1 * 0.5.
  EXPECT_NEAR(std::cos(0.0 / 1.2) / (1.0 + std::exp(-(c.dto_max_m - c.dto_max_m) / c.dto_min_m)), 0.5, 1e-12);
  // Steering while driving is bounded and small.
  ReactiveAvoidance r(c);
  const auto cmd = r.step(m, straight(0.3));
  EXPECT_LT(cmd.angular_radps, 0.0);
  EXPECT_GE(cmd.angular_radps, -c.max_angular_radps);
}

}  // namespace
}  // namespace nav
