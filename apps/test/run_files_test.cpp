// trajectory.csv, events.log and step_hashes.txt on hand-made runs.
#include "apps/run_files.h"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/state_hasher.h"

namespace apps {
namespace {

TEST(TrajectoryCsv, OneRowPerSampleWithTheYawOfTheRotation) {
  sim::RunResult r;
  sim::TrajectorySample s;
  s.stamp_ns = drivers::seconds_to_ns(0.25);
  s.robot.pose.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
  s.robot.pose.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.robot.linear_velocity = Eigen::Vector3d(0.3, 0.0, 0.0);
  s.robot.angular_velocity = Eigen::Vector3d(0.0, 0.0, 0.1);
  s.odometry.pose = {0.9, -1.9, 1.5};
  sim::TrajectorySample near = s;
  near.clearance_m = 0.125;
  near.laser_pitch_rad = -0.25;
  r.trajectory = {s, near};
  // Nothing within reach and no laser are empty cells, not a number.
  EXPECT_EQ(trajectory_csv(r),
            "t_s,x_m,y_m,z_m,yaw_rad,vx_mps,vy_mps,vz_mps,wz_radps,odom_x_m,odom_y_m,odom_yaw_rad,clearance_m,laser_pitch_rad\n"
            "0.25,1,-2,0.5,1.57079633,0.3,0,0,0.1,0.9,-1.9,1.5,,\n"
            "0.25,1,-2,0.5,1.57079633,0.3,0,0,0.1,0.9,-1.9,1.5,0.125,-0.25\n");
}

TEST(EventsLog, EventsThenFailedAssertions) {
  sim::RunResult r;
  r.events = {{drivers::seconds_to_ns(1.0), "open drawer"}};
  r.assertions = {{"no_contact", 4, true, "held", -1, "", {}}, {"reaches_goal", 5, false, "not reached", -1, "", {}}};
  EXPECT_EQ(events_log(r), "1.000000 open drawer\n0.000000 assertion failed: reaches_goal (line 5): not reached\n");
}

TEST(EventsLog, TheRunsOwnCheckHasNoLine) {
  sim::RunResult r;
  r.assertions = {{"stays_in_world", 0, false, "the robot fell out of the world", drivers::seconds_to_ns(3.5), "", {}}};
  EXPECT_EQ(events_log(r), "3.500000 assertion failed: stays_in_world: the robot fell out of the world\n");
}

TEST(StepHashes, OneHashALine) {
  sim::RunResult r;
  r.step_hashes = {1, 2};
  EXPECT_EQ(step_hashes_text(r), sim::hash_hex(1) + "\n" + sim::hash_hex(2) + "\n");
}

}  // namespace
}  // namespace apps
