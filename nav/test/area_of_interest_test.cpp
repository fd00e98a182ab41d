#include "nav/area_of_interest.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(AreaOfInterest, TheTwoDimensionalBaselineHoldsTheScannerLevel) {
  const auto flat = horizontal_scanner();
  EXPECT_EQ(flat.pitch_min_rad, 0.0);
  EXPECT_EQ(flat.pitch_max_rad, 0.0);
  EXPECT_EQ(flat.rate_rad_per_scan, 0.0);
}

}  // namespace
}  // namespace nav
