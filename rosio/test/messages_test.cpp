#include "rosio/messages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rosio/wire_drivers.h"

namespace rosio {
namespace {

drivers::LaserScan lms_scan() {
  drivers::LaserScan s;
  s.stamp_ns = 1'234'567'891;
  s.frame = "laser";
  s.angle_min_rad = -M_PI / 2;
  s.angle_increment_rad = M_PI / 180;
  s.time_increment_ns = 37'037;  // 1/75 s over 360 degrees
  s.scan_time_ns = 13'333'333;
  s.range_min_m = 0.1;
  s.range_max_m = 8.0;
  s.pitch_rad = 0.3;
  for (int i = 0; i < 181; ++i) s.ranges_m.push_back(1.0f + 0.01f * static_cast<float>(i));
  return s;
}

TEST(RosMessages, ALaserScanKeepsItsStampRangesAndPitchAndRoundsItsAnglesToFloat32) {
  const drivers::LaserScan s = lms_scan();
  const auto pitch = pitch_msg(s, "laser_tilt_joint");
  const drivers::LaserScan back = from_msg(to_msg(s), "/scan");
  EXPECT_EQ(back.stamp_ns, s.stamp_ns);
  EXPECT_EQ(back.ranges_m, s.ranges_m);
  EXPECT_EQ(back.frame, "laser");
  EXPECT_EQ(back.angle_min_rad, static_cast<double>(static_cast<float>(s.angle_min_rad)));
  EXPECT_NE(back.angle_min_rad, s.angle_min_rad);  // float32 on the wire
  EXPECT_EQ(back.time_increment_ns, s.time_increment_ns);
  EXPECT_NEAR(static_cast<double>(back.scan_time_ns), static_cast<double>(s.scan_time_ns), 2.0);
  EXPECT_EQ(back.range_max_m, 8.0);
  EXPECT_EQ(pitch.name.at(0), "laser_tilt_joint");
  EXPECT_EQ(pitch.position.at(0), 0.3);
  EXPECT_EQ(from_ros_time(pitch.header.stamp), drivers::scan_middle_ns(s));
}

TEST(RosMessages, AStereoFrameTravelsExactlyButItsBaselineAsFloat32) {
  drivers::StereoFrame f;
  f.stamp_ns = 5'000'000'017;
  f.width = 3;
  f.height = 2;
  f.fx = f.fy = 420.123456789;
  f.cx = 1.5;
  f.cy = 1.0;
  f.baseline_m = 0.12;
  f.disparity_px = {1.5f, std::numeric_limits<float>::quiet_NaN(), 3.25f, 4.f, 5.f, 6.f};
  f.cloud.stamp_ns = f.stamp_ns;
  f.cloud.frame = f.frame;
  f.cloud.width = 3;
  f.cloud.height = 2;
  for (int i = 0; i < 6; ++i) f.cloud.points.push_back({0.1f * static_cast<float>(i), -0.2f, 2.f, static_cast<std::uint8_t>(i), 7, 255});
  const drivers::StereoFrame b = from_msgs(to_msgs(f), {"/d", "/i", "/p"});
  EXPECT_EQ(b.stamp_ns, f.stamp_ns);
  EXPECT_EQ(b.fx, f.fx);
  EXPECT_EQ(b.cx, f.cx);
  EXPECT_EQ(b.baseline_m, static_cast<double>(0.12f));
  EXPECT_EQ(b.disparity_px[0], 1.5f);
  EXPECT_TRUE(std::isnan(b.disparity_px[1]));
  ASSERT_EQ(b.cloud.points.size(), 6u);
  EXPECT_EQ(b.cloud.points[4].x, f.cloud.points[4].x);
  EXPECT_EQ(b.cloud.points[4].r, 4);
  EXPECT_EQ(b.cloud.points[4].b, 255);
  EXPECT_EQ(b.cloud.height, 2u);
}

TEST(RosMessages, ADisparityImageInAnotherEncodingNamesItsTopic) {
  drivers::StereoFrame f;
  f.width = f.height = 1;
  f.disparity_px = {1.f};
  f.cloud.width = f.cloud.height = 1;
  f.cloud.points.resize(1);
  StereoMessages m = to_msgs(f);
  m.disparity.image.encoding = "mono8";
  try {
    from_msgs(m, {"/stereo/disparity", "/i", "/p"});
    FAIL();
  } catch (const MessageError& e) {
    EXPECT_STREQ(e.what(), "/stereo/disparity: disparity image encoded 'mono8', expected 32FC1");
  }
  m = to_msgs(f);
  m.cloud.fields.erase(m.cloud.fields.begin() + 2);  // no z
  EXPECT_THROW(from_msgs(m, {"/d", "/i", "/stereo/points2"}), MessageError);
}

TEST(RosMessages, OdometryYawGoesThroughAQuaternion) {
  drivers::Odometry o;
  o.stamp_ns = 20'000'000;
  o.pose = {1.25, -0.5, 2.9};
  o.linear_mps = 0.4;
  o.angular_radps = -0.1;
  const drivers::Odometry b = from_msg(to_msg(o));
  EXPECT_EQ(b.pose.x_m, 1.25);
  EXPECT_EQ(b.linear_mps, 0.4);
  EXPECT_NEAR(b.pose.yaw_rad, 2.9, 1e-15);
  EXPECT_EQ(b.pose.yaw_rad, yaw_through_quaternion(2.9));
  EXPECT_EQ(b.child_frame, "base_link");
}

TEST(RosMessages, CommandsAreStampedOnArrivalAndServoCommandsKeepTheirSweep) {
  const drivers::VelocityCommand c{7, "base_link", 0.3, -0.2};
  const auto back = from_twist(to_twist(c), 99, "/cmd_vel");
  EXPECT_EQ(back.stamp_ns, 99);
  EXPECT_EQ(back.linear_mps, 0.3);
  drivers::ServoCommand s{5, "laser_mount", -0.1, 0.4, 0.02};
  const auto sb = from_msg(to_msg(s), 8, "/servo");
  EXPECT_EQ(sb.pitch_max_rad, 0.4);
  EXPECT_EQ(sb.rate_rad_per_scan, 0.02);
  std_msgs::Float64MultiArray bad;
  bad.data = {1, 2};
  EXPECT_THROW(from_msg(bad, 8, "/servo"), MessageError);
}

TEST(RosMessages, CountersFromAnotherProtocolAreRefused) {
  const auto m = counters_msg({"a", "b"}, {1, 2});
  EXPECT_EQ(counters_of(m, {"a", "b"}, "/t"), (std::vector<std::int64_t>{1, 2}));
  EXPECT_THROW(counters_of(m, {"a", "c"}, "/t"), MessageError);
}

TEST(RosMessages, ReportsRoundTrip) {
  drivers::StackReport r;
  r.stamp_ns = 3;
  r.objects = {{1, 2, 0.5}, {3, 4, 0.2}};
  r.target = drivers::Point3{1, 2, 0.5};
  r.target_selected_at = drivers::Pose2D{0.5, 0.1, 0.3};
  drivers::StackReport b;
  read_objects(objects_msg(r, "odom"), &b);
  ASSERT_EQ(b.objects.size(), 2u);
  EXPECT_EQ(b.objects[1].y_m, 4);
  ASSERT_TRUE(b.target && b.target_selected_at);
  EXPECT_NEAR(b.target_selected_at->yaw_rad, 0.3, 1e-15);
  const auto pts = points_of(points_msg({{1.5, 2, 3}}, 0, "base_link"), "/o");
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].x_m, 1.5);
}

}  // namespace
}  // namespace rosio
