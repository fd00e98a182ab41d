#include "nav/braking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nav {
namespace {

class AtSpeed : public ::testing::TestWithParam<double> {};

TEST_P(AtSpeed, StopAndSlowDownDistancesGrowByReactionAndBraking) {
  const ReactiveConfig c;
  const double v = GetParam();
  const double grow = v * c.reaction_s + v * v / (2.0 * c.a_max_mps2);
  EXPECT_NEAR(stop_distance_m(c, v), c.dto_min_m + grow, 1e-12);
  EXPECT_NEAR(slow_down_distance_m(c, v), c.dto_max_m + grow, 1e-12);
  // At 1.2 m/s the robot needs 0.72 m to brake: more than the paper's fixed
  // 0.5 m between dto_max and dto_min (issue 12, class 2).
  EXPECT_GT(stop_distance_m(c, v), c.dto_min_m + v * v / 2.0 - 1e-12);
}

TEST_P(AtSpeed, SpeedToStopWithinInvertsTheStoppingDistance) {
  const ReactiveConfig c;
  const double v = GetParam();
  EXPECT_NEAR(speed_to_stop_within(c, stopping_distance_m(c, v)), v, 1e-9);
}

TEST_P(AtSpeed, WithTheDefaultsTheRobotStopsWithinTheLookAheadSoNoCapApplies) {
  const ReactiveConfig c;
  const AoiConfig aoi;
  const double v = GetParam();
  EXPECT_LE(stop_distance_m(c, v) + v * aoi_nod_period_s(aoi, v), aoi_look_ahead_m(aoi, v));
  EXPECT_DOUBLE_EQ(look_ahead_speed_cap(c, aoi, v), v);
}

TEST_P(AtSpeed, WeakBrakesCapTheSpeedAtWhatTheLookAheadAllows) {
  ReactiveConfig c;
  c.a_max_mps2 = 0.2;
  const AoiConfig aoi;
  const double v = GetParam(), cap = look_ahead_speed_cap(c, aoi, v);
  EXPECT_LE(cap, v);
  EXPECT_LE(stop_distance_m(c, cap) + cap * aoi_nod_period_s(aoi, cap), aoi_look_ahead_m(aoi, cap) + 1e-9);
  if (cap < v) {  // the largest such speed: a little faster no longer fits
    const double faster = cap + 1e-3;
    EXPECT_GT(stop_distance_m(c, faster) + faster * aoi_nod_period_s(aoi, faster), aoi_look_ahead_m(aoi, faster));
  }
}

INSTANTIATE_TEST_SUITE_P(Speeds, AtSpeed, ::testing::Values(0.3, 0.6, 0.9, 1.2));

TEST(Braking, NoRoomNoSpeed) {
  const ReactiveConfig c;
  EXPECT_EQ(speed_to_stop_within(c, 0.0), 0.0);
  EXPECT_EQ(speed_to_stop_within(c, -0.1), 0.0);
  EXPECT_EQ(stopping_distance_m(c, 0.0), 0.0);
  ReactiveConfig weak;
  weak.a_max_mps2 = 0.2;
  EXPECT_LT(look_ahead_speed_cap(weak, AoiConfig{}, 1.2), 1.2);
}

}  // namespace
}  // namespace nav
