#include "sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "sim/robot_model.h"
#include "sim/world_model.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

struct Fixture {
  WorldModel world;
  RobotModel robot;
};

// The robot without its watchdog: these tests command once and watch for
// longer than its time-out; the watchdog has tests of its own.
Fixture fixture(const std::string& world_file, bool watchdog = false) {
  const PackageResolver r = test::repo_resolver();
  Fixture f{load_world(test::source_dir() / "worlds" / world_file, r), load_robot(test::source_dir() / "robots/pioneer3dx/robot.yaml", r)};
  if (!watchdog) f.robot.drive.command_timeout_ns = 0;
  return f;
}

void run_for(World* world, double seconds) {
  const auto steps = drivers::seconds_to_ns(seconds) / world->step_ns();
  for (std::int64_t i = 0; i < steps; ++i) world->step();
}

drivers::VelocityCommand forward(double v, double w = 0.0) {
  drivers::VelocityCommand c;
  c.linear_mps = v;
  c.angular_radps = w;
  return c;
}

TEST(World, RobotRestsOnTheFloorAndTracksTheCommandWithinItsAccelerationLimit) {
  const Fixture f = fixture("living_room.yaml");
  World world(f.world, &f.robot, {{-2.0, -1.2, 0.0}, 0.0});
  run_for(&world, 0.05);
  EXPECT_TRUE(world.robot_supported());
  EXPECT_NEAR(world.robot_state().pose.translation().z(), 0.0, 0.005);
  // Level on wheels and caster: the base's z axis points up within 1 degree.
  EXPECT_GT(world.robot_state().pose.linear()(2, 2), std::cos(M_PI / 180.0));
  world.set_velocity_command(forward(0.3));
  run_for(&world, 0.1);
  // 1 m/s^2 for 0.1 s: the base cannot be at 0.3 m/s yet.
  EXPECT_LT(world.odometry().linear_mps, 0.11);
  EXPECT_GT(world.odometry().linear_mps, 0.08);
  run_for(&world, 2.0);
  EXPECT_NEAR(world.odometry().linear_mps, 0.3, 0.003);
  EXPECT_GT(world.robot_state().pose.linear()(2, 2), std::cos(M_PI / 180.0));
  EXPECT_NEAR(world.odometry().pose.y_m, 0.0, 0.01);
}

TEST(World, TheBaseBrakesToAStopWhenCommandsStopComingForItsTimeout) {
  const Fixture f = fixture("living_room.yaml", true);
  ASSERT_EQ(f.robot.drive.command_timeout_ns, 2 * drivers::kNsPerSecond);  // robot.yaml: ARCOS's default
  World world(f.world, &f.robot, {{-2.0, -1.2, 0.0}, 0.0});
  world.set_velocity_command(forward(0.3));
  run_for(&world, 1.9);
  EXPECT_FALSE(world.base_watchdog_stopped());
  EXPECT_NEAR(world.odometry().linear_mps, 0.3, 0.003);
  run_for(&world, 0.2);  // 2.1 s since the command
  EXPECT_TRUE(world.base_watchdog_stopped());
  run_for(&world, 0.4);  // 1 m/s^2: stopped within 0.3 s
  EXPECT_NEAR(world.odometry().linear_mps, 0.0, 1e-3);
  world.set_velocity_command(forward(0.3));
  EXPECT_FALSE(world.base_watchdog_stopped());
  run_for(&world, 0.5);
  EXPECT_NEAR(world.odometry().linear_mps, 0.3, 0.003);
}

TEST(World, CommandsRepeatedWithinTheTimeoutKeepTheBaseGoing) {
  const Fixture f = fixture("living_room.yaml", true);
  World world(f.world, &f.robot, {{-2.0, -1.2, 0.0}, 0.0});
  for (int i = 0; i < 30; ++i) {
    world.set_velocity_command(forward(0.3));
    run_for(&world, 0.2);
  }
  EXPECT_FALSE(world.base_watchdog_stopped());
  EXPECT_NEAR(world.odometry().linear_mps, 0.3, 0.003);
}

TEST(World, TurnsOnTheSpotAndOdometryFollowsTheTruePose) {
  const Fixture f = fixture("living_room.yaml");
  World world(f.world, &f.robot, {{-2.0, -1.2, 0.5}, 0.0});
  world.set_velocity_command(forward(0.0, 1.0));
  run_for(&world, 1.5);
  const auto odom = world.odometry();
  EXPECT_GT(odom.pose.yaw_rad, 1.0);
  EXPECT_LT(std::hypot(odom.pose.x_m, odom.pose.y_m), 0.02);
  const Eigen::Matrix3d r = world.robot_state().pose.linear();
  EXPECT_NEAR(std::remainder(std::atan2(r(1, 0), r(0, 0)) - 0.5 - odom.pose.yaw_rad, 2 * M_PI), 0.0, 1e-6);
  // The wheels turn opposite ways on the spot.
  EXPECT_LT(world.robot_joint_position("left_wheel_joint") * world.robot_joint_position("right_wheel_joint"), 0.0);
}

TEST(World, RobotDrivenBlindlyOffTheDescendingStairFalls) {
  const Fixture f = fixture("hall.yaml");
  World world(f.world, &f.robot, {{1.5, 0.0, 0.0}, 0.0});
  world.set_velocity_command(forward(0.4));
  run_for(&world, 1.0);
  const double z_before = world.robot_state().pose.translation().z();
  EXPECT_NEAR(z_before, 0.0, 0.01);
  run_for(&world, 6.0);
  const BodyState s = world.robot_state();
  EXPECT_GT(s.pose.translation().x(), 3.0);               // it went past the edge at x = 3
  EXPECT_LT(s.pose.translation().z(), z_before - 0.15);   // and down at least a step
}

TEST(World, RobotPushesACanItDrivesInto) {
  const Fixture f = fixture("living_room.yaml");
  // can_1 stands at (2.8, 0.4); drive straight at it from 1.5 m away.
  World world(f.world, &f.robot, {{1.3, 0.4, 0.0}, 0.0});
  const Eigen::Vector3d can_start = world.body_state("can_1").pose.translation();
  world.set_velocity_command(forward(0.3));
  run_for(&world, 7.0);
  const Eigen::Vector3d can_end = world.body_state("can_1").pose.translation();
  EXPECT_GT(can_end.x() - can_start.x(), 0.3);
}

TEST(World, DrawerOpensToItsLimitOnAScriptedTargetAndCloses) {
  const Fixture f = fixture("kitchen.yaml");
  World world(f.world, nullptr, {});
  run_for(&world, 0.2);
  EXPECT_NEAR(world.joint_position("cabinet", "drawer_joint"), 0.0, 0.002);
  world.set_joint_target("cabinet", "drawer_joint", 0.9);  // beyond the 0.40 m limit: clamped
  run_for(&world, 0.4);
  const double midway = world.joint_position("cabinet", "drawer_joint");
  EXPECT_GT(midway, 0.1);
  EXPECT_LT(midway, 0.35);  // 0.5 m/s limit: still moving
  run_for(&world, 1.5);
  EXPECT_NEAR(world.joint_position("cabinet", "drawer_joint"), 0.40, 0.005);
  // The drawer front moved into the room along the world's -x (cabinet faces -x).
  EXPECT_LT(world.body_state("cabinet/drawer").pose.translation().x(), 2.72 - 0.35);
  world.set_joint_target("cabinet", "drawer_joint", 0.0);
  run_for(&world, 1.5);
  EXPECT_NEAR(world.joint_position("cabinet", "drawer_joint"), 0.0, 0.005);
  EXPECT_THROW(world.set_joint_target("cabinet", "no_such_joint", 0.1), std::invalid_argument);
  EXPECT_THROW(world.set_joint_target("no_such_model", "drawer_joint", 0.1), std::invalid_argument);
}

// visuals() places offsets gathered at construction: each must be, to the
// bit, the body's pose now times its link's pose (the robot's with the
// joints now) times the visual's offset, as if composed afresh.
TEST(World, VisualsAreTheBodyPoseTimesTheirOffsetsToTheBit) {
  const Fixture f = fixture("living_room.yaml");
  World world(f.world, &f.robot, {{-2.0, -1.2, 0.3}, 0.0});
  world.set_velocity_command(forward(0.3, 0.5));
  run_for(&world, 0.3);
  world.set_robot_joint_position("laser_tilt_joint", 0.4);
  std::map<std::string, std::vector<PlacedVisual>> by_body;
  for (const auto& v : world.visuals()) by_body[v.body].push_back(v);

  const Articulation& a = *f.robot.articulation;
  const Eigen::Isometry3d base = world.robot_state().pose;
  std::size_t i = 0;
  const auto& robot = by_body.at(world.robot_body_name());
  for (const auto& link : a.links) {
    const Eigen::Isometry3d in_base = world.robot_link_in_base(link.name);
    for (const auto& v : link.visuals) {
      ASSERT_LT(i, robot.size());
      EXPECT_TRUE((robot[i].pose.matrix().array() == (base * in_base * v.pose).matrix().array()).all()) << link.name;
      EXPECT_EQ(robot[i].geometry, &v.geometry);
      EXPECT_EQ(robot[i].rgba, v.rgba);
      ++i;
    }
  }
  EXPECT_EQ(i, robot.size());

  for (const auto& body : world.bodies()) {
    const bool scene = std::any_of(f.world.bodies.begin(), f.world.bodies.end(),
                                   [&](const BodyModel& b) { return b.name == body.name; });
    if (!scene) continue;
    const auto& visuals = by_body.at(body.name);
    ASSERT_EQ(visuals.size(), body.shapes.size()) << body.name;
    for (std::size_t k = 0; k < visuals.size(); ++k) {
      EXPECT_TRUE((visuals[k].pose.matrix().array() == (body.pose * body.shapes[k].pose).matrix().array()).all());
      EXPECT_EQ(visuals[k].rgba, body.shapes[k].material->rgba);
    }
  }
}

TEST(World, CansStandStillWhenNothingTouchesThem) {
  const Fixture f = fixture("kitchen.yaml");
  World world(f.world, nullptr, {});
  const Eigen::Vector3d start = world.body_state("can_1").pose.translation();
  run_for(&world, 2.0);
  EXPECT_LT((world.body_state("can_1").pose.translation() - start).norm(), 0.002);
}

}  // namespace
}  // namespace sim
