// Resting bodies: asleep from the start, out of Bullet's world while
// nothing awake is near (src/world_dormant.cpp), and back, with their
// support, when something comes.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "sim/robot_model.h"
#include "sim/world.h"
#include "sim/world_model.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

BodyModel resting_box(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, double mass_kg) {
  BodyModel b;
  b.name = name;
  b.is_static = mass_kg <= 0.0;
  b.mass_kg = mass_kg;
  b.pose.translation() = centre;
  b.shapes.push_back({Eigen::Isometry3d::Identity(), Box{size}, "default"});
  return b;
}

BodyModel resting_can(const std::string& name, double x, double y, double z) {
  BodyModel b;
  b.name = name;
  b.is_static = false;
  b.mass_kg = 0.3;
  b.pose.translation() = Eigen::Vector3d(x, y, z);
  b.shapes.push_back({Eigen::Isometry3d::Identity(), Cylinder{0.033, 0.12}, "default"});
  return b;
}

WorldModel floor_with(std::vector<BodyModel> bodies) {
  WorldModel w;
  w.name = "resting";
  w.materials["default"] = Material{"default"};
  w.bodies.push_back(resting_box("floor", {0, 0, -0.05}, {20, 20, 0.1}, 0.0));
  for (auto& b : bodies) w.bodies.push_back(std::move(b));
  return w;
}

std::size_t index_of(const World& w, const std::string& name) {
  const auto names = w.body_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

void advance(World* world, double seconds) {
  const auto steps = drivers::seconds_to_ns(seconds) / world->step_ns();
  for (std::int64_t i = 0; i < steps; ++i) world->step();
}

TEST(RestingBodies, ABodyRestingAtTheStartSleepsAtOnceAndOneInTheAirFallsFirst) {
  const WorldModel model = floor_with({resting_can("standing", 0, 0, 0.06), resting_box("dropped", {1, 0, 0.5}, {0.1, 0.1, 0.1}, 0.5)});
  World world(model, nullptr, {});
  advance(&world, 0.01);
  EXPECT_FALSE(world.body_awake(index_of(world, "standing")));  // not after Bullet's 2 s
  EXPECT_TRUE(world.body_awake(index_of(world, "dropped")));
  advance(&world, 2.0);
  EXPECT_NEAR(world.body_state("dropped").pose.translation().z(), 0.05, 0.005);  // it fell and landed
  EXPECT_NEAR(world.body_state("standing").pose.translation().z(), 0.06, 1e-4);
}

// On a slope it would slide down (35 deg, friction 0.6: 1.2 m/s^2), a box
// placed on it at rest slides: only level supports put a body to sleep at
// the start.
TEST(RestingBodies, ABoxPlacedOnASlopeSlidesDownIt) {
  const double tilt = 35.0 * std::numbers::pi / 180.0;
  BodyModel ramp = resting_box("ramp", {0, 0, 1.0}, {2.0, 1.0, 0.1}, 0.0);  // in the air: the box stays on it
  ramp.pose.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  BodyModel box = resting_box("box", {0, 0, 0}, {0.1, 0.1, 0.1}, 0.5);
  box.pose.linear() = ramp.pose.linear();
  box.pose.translation() = ramp.pose * Eigen::Vector3d(-0.5, 0, 0.05 + 0.05);  // up the slope, its bottom face on the ramp's top
  const WorldModel model = floor_with({ramp, box});
  World world(model, nullptr, {});
  const Eigen::Vector3d start = world.body_state("box").pose.translation();
  advance(&world, 0.5);
  EXPECT_GT((world.body_state("box").pose.translation() - start).norm(), 0.05);
}

TEST(RestingBodies, ABoxOnADormantBoxIsCarriedByItWhenWoken) {
  const WorldModel model = floor_with({resting_box("lower", {0, 0, 0.15}, {0.3, 0.3, 0.3}, 5.0), resting_box("upper", {0, 0, 0.4}, {0.2, 0.2, 0.2}, 1.0)});
  World world(model, nullptr, {});
  advance(&world, 0.5);
  ASSERT_FALSE(world.body_awake(index_of(world, "upper")));
  // Out of Bullet's world, the lower box would let the upper one fall
  // through it; woken with it, it carries it.
  world.set_body_velocity("upper", {0.05, 0, 0}, {0, 0, 0});
  advance(&world, 0.5);
  EXPECT_TRUE(world.body_awake(index_of(world, "upper")));
  EXPECT_GT(world.body_state("upper").pose.translation().z(), 0.39);
}

TEST(RestingBodies, BulletsRayTestMeetsADormantBody) {
  const WorldModel model = floor_with({resting_can("standing", 2, 0, 0.06)});
  World world(model, nullptr, {});
  advance(&world, 0.5);
  ASSERT_FALSE(world.body_awake(index_of(world, "standing")));
  const BulletRayHit hit = world.bullet_ray_test({0, 0, 0.06}, {1, 0, 0}, 5.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.body, "standing");
  EXPECT_NEAR(hit.range_m, 2.0 - 0.033, 0.002);
}

TEST(RestingBodies, TheRobotWakesAndPushesADormantCan) {
  const PackageResolver r = test::repo_resolver();
  RobotModel robot = load_robot(test::source_dir() / "robots/pioneer3dx/robot.yaml", r);
  robot.drive.command_timeout_ns = 0;
  const WorldModel model = floor_with({resting_can("can", 2.0, 0.0, 0.06)});
  World world(model, &robot, {{0.0, 0.0, 0.0}, 0.0});
  advance(&world, 1.0);
  ASSERT_FALSE(world.body_awake(index_of(world, "can")));  // asleep, out of Bullet's world
  drivers::VelocityCommand c;
  c.linear_mps = 0.3;
  world.set_velocity_command(c);
  bool touched = false;
  for (int i = 0; i < 8000; ++i) {
    world.step();
    const auto contacts = world.robot_contacts();
    touched = touched || std::count(contacts.begin(), contacts.end(), "can") > 0;
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(world.body_state("can").pose.translation().x(), 2.3);
}

// Bullet's collision pools hold 256 manifolds (world.cpp); a pile with
// more contacts than that takes the rest from the heap. 400 boxes side by
// side, dropped 5 mm onto the floor, make ~1,100 touching pairs: they all
// land and stay in their places.
TEST(RestingBodies, MoreContactsThanTheCollisionPoolsHoldAreStillContacts) {
  std::vector<BodyModel> boxes;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      boxes.push_back(resting_box("box_" + std::to_string(i) + "_" + std::to_string(j), {0.1 * i, 0.1 * j, 0.055}, {0.1, 0.1, 0.1}, 0.5));
    }
  }
  const WorldModel model = floor_with(std::move(boxes));
  World world(model, nullptr, {});
  advance(&world, 0.3);
  for (int i = 0; i < 20; i += 3) {
    for (int j = 0; j < 20; j += 3) {
      const Eigen::Vector3d p = world.body_state("box_" + std::to_string(i) + "_" + std::to_string(j)).pose.translation();
      EXPECT_NEAR(p.z(), 0.05, 0.003) << i << ", " << j;
      EXPECT_NEAR(p.x(), 0.1 * i, 0.01) << i << ", " << j;
      EXPECT_NEAR(p.y(), 0.1 * j, 0.01) << i << ", " << j;
    }
  }
}

}  // namespace
}  // namespace sim
