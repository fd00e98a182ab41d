#include "stack_inputs.h"

#include <gtest/gtest.h>

namespace rosio::detail {
namespace {

sensor_msgs::LaserScan scan_at(drivers::TimeNs t) {
  drivers::LaserScan s;
  s.stamp_ns = t;
  s.angle_increment_rad = 0.01;
  s.time_increment_ns = 10'000;
  s.range_max_m = 8;
  s.ranges_m.assign(11, 1.0f);  // centre beam at t + 50 us
  return to_msg(s);
}

sensor_msgs::JointState joint_at(drivers::TimeNs t, double pitch, const std::string& name = "laser_tilt_joint") {
  sensor_msgs::JointState j;
  j.header.stamp = to_ros_time(t);
  j.name = {"wheel", name};
  j.position = {9.0, pitch};
  return j;
}

StackInputs inputs() { return StackInputs(RosConfig{}, {[](const drivers::VelocityCommand&) {}, [](const drivers::ServoCommand&) {}}); }

TEST(StackInputs, AScanTakesThePitchStampedAtItsCentreBeam) {
  StackInputs in = inputs();
  drivers::LaserScan out;
  in.on_scan(scan_at(1'000'000));
  EXPECT_FALSE(in.next_scan(&out));  // its pitch is still to come
  in.on_joints(joint_at(1'050'000, 0.25));
  ASSERT_TRUE(in.next_scan(&out));
  EXPECT_EQ(out.pitch_rad, 0.25);
}

TEST(StackInputs, AScanBetweenJointSamplesTakesTheInterpolatedPitch) {
  StackInputs in = inputs();
  in.on_joints(joint_at(0, 0.0));
  in.on_scan(scan_at(4'950'000));  // centre at 5 ms
  in.on_joints(joint_at(10'000'000, 0.2));
  drivers::LaserScan out;
  ASSERT_TRUE(in.next_scan(&out));
  EXPECT_DOUBLE_EQ(out.pitch_rad, 0.1);
}

TEST(StackInputs, OtherJointsAreIgnored) {
  StackInputs in = inputs();
  in.on_scan(scan_at(0));
  in.on_joints(joint_at(50'000, 0.3, "some_other_joint"));
  drivers::LaserScan out;
  EXPECT_FALSE(in.next_scan(&out));
}

TEST(StackInputs, AStereoFrameIsWholeOnceItsThreeMessagesAreIn) {
  StackInputs in = inputs();
  drivers::StereoFrame f;
  f.stamp_ns = 7;
  f.width = f.height = 1;
  f.disparity_px = {2.f};
  f.cloud.stamp_ns = 7;
  f.cloud.width = f.cloud.height = 1;
  f.cloud.points.resize(1);
  const StereoMessages m = to_msgs(f);
  drivers::StereoFrame out;
  in.on_cloud(m.cloud);
  in.on_disparity(m.disparity);
  EXPECT_FALSE(in.next_frame(&out));
  in.on_info(m.info);
  ASSERT_TRUE(in.next_frame(&out));
  EXPECT_EQ(out.stamp_ns, 7);
  EXPECT_FALSE(in.next_frame(&out));
}

}  // namespace
}  // namespace rosio::detail
