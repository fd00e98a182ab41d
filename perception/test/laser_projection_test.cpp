#include "perception/laser_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace perception {
namespace {

drivers::LaserScan scan_of(std::vector<float> ranges, double pitch) {
  drivers::LaserScan s;
  s.angle_min_rad = -std::numbers::pi / 2;
  s.angle_increment_rad = std::numbers::pi / static_cast<double>(ranges.size() - 1);
  s.range_min_m = 0.05;
  s.range_max_m = 8.0;
  s.pitch_rad = pitch;
  s.ranges_m = std::move(ranges);
  return s;
}

TEST(LaserProjection, Equation3RotatesTheScanPlaneByThePitchAndAddsTheMount) {
  const LaserMount mount;  // t_s = (0.12, 0, 0.357)
  const auto level = project_scan(scan_of({2.0f, 2.0f, 2.0f}, 0.0), mount);
  EXPECT_NEAR((level[1].p - Eigen::Vector3d(2.12, 0, 0.357)).norm(), 0.0, 1e-6);  // straight ahead
  EXPECT_NEAR((level[0].p - Eigen::Vector3d(0.12, -2.0, 0.357)).norm(), 0.0, 1e-6);  // to the right
  // Pitched down by 30 deg: the forward beam drops, the sideways beam does not.
  const double pitch = std::numbers::pi / 6;
  const auto down = project_scan(scan_of({2.0f, 2.0f, 2.0f}, pitch), mount);
  EXPECT_NEAR((down[1].p - Eigen::Vector3d(0.12 + 2 * std::cos(pitch), 0, 0.357 - 2 * std::sin(pitch))).norm(), 0.0, 1e-6);
  EXPECT_NEAR((down[2].p - Eigen::Vector3d(0.12, 2.0, 0.357)).norm(), 0.0, 1e-6);
}

TEST(LaserProjection, FlagsMaxRangeAndTooShortReadings) {
  const auto points = project_scan(scan_of({8.0f, 0.01f, 3.0f}, 0.0), LaserMount{});
  EXPECT_TRUE(points[0].max_range);
  EXPECT_TRUE(points[1].max_range);
  EXPECT_FALSE(points[2].max_range);
}

}  // namespace
}  // namespace perception
