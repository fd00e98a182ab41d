#include "nav/area_of_interest.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "config/load_error.h"

namespace nav {
namespace {

TEST(AreaOfInterest, FastCoversExactlyTheVirtualCorridorFromDmin) {
  const AoiConfig c;
  const auto fast = area_of_interest(c, c.max_speed_mps);
  const double ahead = c.d_min_fast_m + c.front_m - c.laser_x_m;
  // The lowest beam meets the floor at d_min, the highest the robot's top.
  EXPECT_NEAR(c.laser_z_m - ahead * std::tan(fast.pitch_max_rad), 0.0, 1e-9);
  EXPECT_NEAR(c.laser_z_m - ahead * std::tan(fast.pitch_min_rad), c.robot_height_m, 1e-9);
}

TEST(AreaOfInterest, SlowLooksUpAtTheWallsAndNodsSlower) {
  const AoiConfig c;
  const auto slow = area_of_interest(c, 0.05), fast = area_of_interest(c, c.max_speed_mps);
  EXPECT_LT(slow.pitch_min_rad, fast.pitch_min_rad);  // more upward
  EXPECT_GT(slow.pitch_max_rad, fast.pitch_max_rad);  // d_min nearer: steeper down
  EXPECT_LE(slow.rate_rad_per_scan, fast.rate_rad_per_scan);
  const auto still = area_of_interest(c, 0.0);
  EXPECT_NEAR(still.pitch_min_rad, -c.look_up_slow_rad, 1e-9);
  EXPECT_DOUBLE_EQ(still.rate_rad_per_scan, c.min_rate_rad);
}

TEST(AreaOfInterest, TheLookAheadKeepsGrowingPastThePapersSpeeds) {
  const AoiConfig c;
  // Up to max_speed as before; then on to d_min_top at the top speed, so
  // that braking from 0.9 and 1.2 m/s fits into it (braking_test.cpp).
  EXPECT_DOUBLE_EQ(aoi_look_ahead_m(c, 0.0), c.d_min_slow_m);
  EXPECT_DOUBLE_EQ(aoi_look_ahead_m(c, c.max_speed_mps), c.d_min_fast_m);
  EXPECT_GT(aoi_look_ahead_m(c, 0.9), c.d_min_fast_m);
  EXPECT_DOUBLE_EQ(aoi_look_ahead_m(c, c.top_speed_mps), c.d_min_top_m);
  EXPECT_DOUBLE_EQ(aoi_look_ahead_m(c, 2.0 * c.top_speed_mps), c.d_min_top_m);
  // The lowest beam meets the floor there.
  const auto top = area_of_interest(c, c.top_speed_mps);
  EXPECT_NEAR(c.laser_z_m - (c.d_min_top_m + c.front_m - c.laser_x_m) * std::tan(top.pitch_max_rad), 0.0, 1e-9);
}

TEST(AreaOfInterest, ANodIsTwiceTheSpanAtTheRate) {
  const AoiConfig c;
  for (const double v : {0.0, 0.3, 0.6, 1.2}) {
    const auto cmd = area_of_interest(c, v);
    EXPECT_NEAR(aoi_nod_period_s(c, v), 2 * (cmd.pitch_max_rad - cmd.pitch_min_rad) / cmd.rate_rad_per_scan * c.scan_period_s, 1e-12);
  }
  // Fast, the robot moves about travel_per_nod per nod (the rate's upper bound allowing).
  EXPECT_LE(0.6 * aoi_nod_period_s(c, 0.6), c.travel_per_nod_m + 1e-9);
}

TEST(AreaOfInterest, TheTwoDimensionalBaselineHoldsTheScannerLevel) {
  const auto flat = horizontal_scanner();
  EXPECT_EQ(flat.pitch_min_rad, 0.0);
  EXPECT_EQ(flat.pitch_max_rad, 0.0);
  EXPECT_EQ(flat.rate_rad_per_scan, 0.0);
}

// The servo's pitch-rate limits are configuration (issue 14: swept), and
// left out they are the paper's 1..6 deg per scan to the bit.
TEST(AreaOfInterest, ThePitchRateLimitsAreConfiguration) {
  const AoiConfig defaults = load_aoi_config(config::YamlNode::from_text("{}", "test.yaml", ""));
  EXPECT_EQ(defaults.min_rate_rad, AoiConfig{}.min_rate_rad);
  EXPECT_EQ(defaults.max_rate_rad, AoiConfig{}.max_rate_rad);
  const AoiConfig slow = load_aoi_config(config::YamlNode::from_text("{min_rate_deg: 0.1, max_rate_deg: 0.5}", "test.yaml", ""));
  EXPECT_NEAR(slow.max_rate_rad, 0.5 * std::numbers::pi / 180.0, 1e-12);
  // A slower limit nods slower at speed.
  EXPECT_GT(aoi_nod_period_s(slow, 0.6), 2.0 * aoi_nod_period_s(defaults, 0.6));
  EXPECT_THROW(load_aoi_config(config::YamlNode::from_text("{min_rate_deg: 2, max_rate_deg: 1}", "test.yaml", "")), config::LoadError);
}

}  // namespace
}  // namespace nav
