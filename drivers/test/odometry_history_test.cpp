#include "drivers/odometry_history.h"

#include <gtest/gtest.h>

#include <numbers>

#include "drivers/laser_scan.h"

namespace drivers {
namespace {

constexpr TimeNs kMs = kNsPerMillisecond;

Odometry reading(TimeNs t, Pose2D pose, double v = 0.0, double w = 0.0) {
  Odometry o;
  o.stamp_ns = t;
  o.pose = pose;
  o.linear_mps = v;
  o.angular_radps = w;
  return o;
}

TEST(OdometryHistory, KeepsAboutASpanOfReadingsOldestFirst) {
  OdometryHistory h;  // one second
  for (TimeNs t = 0; t <= 3 * kNsPerSecond; t += 20 * kMs) h.push(reading(t, {ns_to_seconds(t), 0, 0}));
  ASSERT_EQ(h.size(), 51u);  // 50 Hz: the newest and the 50 periods before it
  EXPECT_EQ(h[0].stamp_ns, 2 * kNsPerSecond);
  EXPECT_EQ(h.newest().stamp_ns, 3 * kNsPerSecond);
  // The same stamp again replaces the newest; an older one is ignored.
  h.push(reading(3 * kNsPerSecond, {9, 0, 0}));
  h.push(reading(2500 * kMs, {7, 0, 0}));
  EXPECT_EQ(h.size(), 51u);
  EXPECT_DOUBLE_EQ(h.newest().pose.x_m, 9.0);
}

TEST(OdometryHistory, APoseBetweenTwoReadingsIsInterpolated) {
  OdometryHistory h;
  h.push(reading(0, {0, 0, 0}));
  h.push(reading(20 * kMs, {0.006, 0.002, 0.01}, 0.3, 0.5));
  h.push(reading(40 * kMs, {0.012, 0.004, 0.02}, 0.3, 0.5));
  // A scan's middle 3.33 ms after the second reading: a sixth of the way on.
  const Pose2D p = pose_at(h, 23'330'000);
  const double f = 3.33 / 20.0;
  EXPECT_NEAR(p.x_m, 0.006 + f * 0.006, 1e-15);
  EXPECT_NEAR(p.y_m, 0.002 + f * 0.002, 1e-15);
  EXPECT_NEAR(p.yaw_rad, 0.01 + f * 0.01, 1e-15);
  // At a reading's own stamp: that reading, to the bit.
  EXPECT_EQ(pose_at(h, 20 * kMs).x_m, 0.006);
  // Before the oldest: the oldest, held.
  EXPECT_EQ(pose_at(h, -5 * kMs).x_m, 0.0);
}

TEST(OdometryHistory, YawIsInterpolatedTheShortWayAcrossPi) {
  OdometryHistory h;
  h.push(reading(0, {0, 0, std::numbers::pi - 0.01}));
  h.push(reading(20 * kMs, {0, 0, -std::numbers::pi + 0.01}));  // wrapped: the base turned +0.02 rad
  EXPECT_NEAR(pose_at(h, 10 * kMs).yaw_rad, std::numbers::pi, 1e-12);
}

TEST(OdometryHistory, AfterTheNewestTheTwistExtrapolatesForAtMostOnePeriod) {
  OdometryHistory h;
  h.push(reading(0, {0, 0, 0}, 0.5, 0.0));
  EXPECT_EQ(pose_at(h, 10 * kMs).x_m, 0.0);  // one reading: no period known, held
  h.push(reading(20 * kMs, {0.01, 0, 0}, 0.5, 0.0));
  EXPECT_NEAR(pose_at(h, 30 * kMs).x_m, 0.01 + 0.5 * 0.010, 1e-15);
  // A driver silent for longer: the pose stops one period on.
  EXPECT_NEAR(pose_at(h, 200 * kMs).x_m, 0.01 + 0.5 * 0.020, 1e-15);
  // Turning: along the arc, heading at mid-interval.
  OdometryHistory turn;
  turn.push(reading(0, {0, 0, 0}, 1.0, 1.0));
  turn.push(reading(20 * kMs, {0, 0, 0}, 1.0, 1.0));
  const Pose2D p = pose_at(turn, 40 * kMs);
  EXPECT_NEAR(p.x_m, 0.02 * std::cos(0.01), 1e-15);
  EXPECT_NEAR(p.y_m, 0.02 * std::sin(0.01), 1e-15);
  EXPECT_NEAR(p.yaw_rad, 0.02, 1e-15);
}

TEST(OdometryHistory, AnEmptyHistoryGivesTheOrigin) {
  const Pose2D p = pose_at(OdometryHistory{}, 5);
  EXPECT_EQ(p.x_m, 0.0);
  EXPECT_EQ(p.yaw_rad, 0.0);
}

TEST(LaserScan, TheMiddleIsTheCentreBeamsTime) {
  LaserScan s;
  s.stamp_ns = 1000;
  s.time_increment_ns = 37'000;
  s.ranges_m.assign(181, 1.0f);
  EXPECT_EQ(scan_middle_ns(s), 1000 + 90 * 37'000);  // 3.33 ms into the sweep
  s.ranges_m.clear();
  EXPECT_EQ(scan_middle_ns(s), 1000);
}

}  // namespace
}  // namespace drivers
