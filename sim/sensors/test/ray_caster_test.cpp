#include "sim/ray_caster.h"

#include "sim/bullet_triangle_reference.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <numbers>

#include "sim/robot_model.h"
#include "sim/world.h"
#include "sim/world_model.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

struct Kitchen {
  WorldModel world = load_world(test::source_dir() / "worlds/kitchen.yaml", test::repo_resolver());
  RobotModel robot = load_robot(test::source_dir() / "robots/pioneer3dx/robot.yaml", test::repo_resolver());
};

// Nodding-laser fans from three places in the kitchen plus a camera-like
// grid: the rays the sensors cast.
std::vector<Ray> kitchen_rays() {
  std::vector<Ray> rays;
  for (const Eigen::Vector3f& origin : {Eigen::Vector3f(0.5f, 0.0f, 0.357f), Eigen::Vector3f(1.6f, 0.4f, 0.357f), Eigen::Vector3f(-1.0f, 0.8f, 0.52f)}) {
    for (int p = -30; p <= 40; p += 2) {
      const float pitch = static_cast<float>(p) * std::numbers::pi_v<float> / 180.0f;
      for (int b = 0; b <= 180; ++b) {
        const float yaw = static_cast<float>(b - 90) * std::numbers::pi_v<float> / 180.0f;
        rays.push_back({origin, Eigen::Vector3f(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch)), 8.0f});
      }
    }
  }
  return rays;
}

TEST(RayCaster, AgreesWithBulletWithin1mmOnEveryRayInTheKitchen) {
  const Kitchen k;
  const World world(k.world, nullptr, {});
  RayCaster caster(world, {});
  const BulletTriangleReference bullet(world, {});
  const auto rays = kitchen_rays();
  std::vector<RayHit> hits(rays.size());
  caster.cast(rays, hits);
  int compared = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const BulletRayHit ref = bullet.ray_test(rays[i].origin.cast<double>(), rays[i].direction.cast<double>(), rays[i].max_range_m);
    ASSERT_EQ(hits[i].hit(), ref.hit) << "ray " << i << " from " << rays[i].origin.transpose() << " along "
                                      << rays[i].direction.transpose() << ": nodsim range " << hits[i].range_m << " on "
                                      << (hits[i].hit() ? world.bodies()[static_cast<std::size_t>(hits[i].body)].name : "-")
                                      << ", Bullet " << ref.range_m << " on " << ref.body;
    if (!ref.hit) continue;
    ASSERT_NEAR(hits[i].range_m, ref.range_m, 1e-3) << "ray " << i << " body " << ref.body;
    ++compared;
  }
  EXPECT_GT(compared, static_cast<int>(rays.size()) * 9 / 10);
}

TEST(RayCaster, RangesToBoxesCylindersAndSpheresMatchTheAnalyticShapes) {
  WorldModel w;
  w.name = "analytic";
  w.materials["default"] = Material{"default"};
  BodyModel wall{"wall", true, 0.0, Eigen::Isometry3d::Identity(), {}};
  wall.pose.translation() = Eigen::Vector3d(3.05, 0, 1);
  wall.shapes.push_back({Eigen::Isometry3d::Identity(), Box{{0.1, 4, 2}}, "default"});
  BodyModel post{"post", true, 0.0, Eigen::Isometry3d::Identity(), {}};
  post.pose.translation() = Eigen::Vector3d(1.0, 1.0, 0.5);
  post.shapes.push_back({Eigen::Isometry3d::Identity(), Cylinder{0.1, 1.0}, "default"});
  BodyModel ball{"ball", false, 1.0, Eigen::Isometry3d::Identity(), {}};
  ball.pose.translation() = Eigen::Vector3d(1.0, -1.0, 0.5);
  ball.shapes.push_back({Eigen::Isometry3d::Identity(), Sphere{0.2}, "default"});
  w.bodies = {wall, post, ball};
  const World world(w, nullptr, {});
  RayCaster caster(world, {});
  const RayHit h_wall = caster.cast({Eigen::Vector3f(0, 0, 0.5f), Eigen::Vector3f::UnitX(), 10});
  EXPECT_NEAR(h_wall.range_m, 3.0f, 1e-5f);
  EXPECT_NEAR(h_wall.normal.x(), -1.0f, 1e-5f);
  const RayHit h_post = caster.cast({Eigen::Vector3f(0, 1.05f, 0.5f), Eigen::Vector3f::UnitX(), 10});
  EXPECT_NEAR(h_post.range_m, 1.0f - std::sqrt(0.01f - 0.0025f), 6e-5f);  // the 0.1 m circle, within the 0.05 mm facets
  EXPECT_EQ(world.bodies()[static_cast<std::size_t>(h_post.body)].name, "post");
  const RayHit h_top = caster.cast({Eigen::Vector3f(1.0f, 1.0f, 2.0f), -Eigen::Vector3f::UnitZ(), 10});
  EXPECT_NEAR(h_top.range_m, 1.0f, 1e-5f);  // the cap at z = 1
  EXPECT_NEAR(h_top.normal.z(), 1.0f, 1e-5f);
  const RayHit h_ball = caster.cast({Eigen::Vector3f(0, -1.0f, 0.5f), Eigen::Vector3f::UnitX(), 10});
  EXPECT_NEAR(h_ball.range_m, 0.8f, 1e-4f);
  EXPECT_FALSE(caster.cast({Eigen::Vector3f(0, 0, 0.5f), -Eigen::Vector3f::UnitX(), 10}).hit());
}

TEST(RayCaster, FollowsMovingBodiesAfterSync) {
  const Kitchen k;
  World world(k.world, &k.robot, {{0.0, 1.2, 0.0}, 0.0});
  RayCaster caster(world, {world.robot_body_name()});
  // A ray along the floor toward can_1 at (0.5, 1.2), from behind the robot's own body: the robot is not seen.
  const Ray ray{Eigen::Vector3f(-0.5f, 1.2f, 0.06f), Eigen::Vector3f::UnitX(), 5};
  const float before = caster.cast(ray).range_m;
  EXPECT_NEAR(before, 1.0f - 0.033f, 1e-3f);
  drivers::VelocityCommand push;
  push.linear_mps = 0.4;
  world.set_velocity_command(push);
  for (int i = 0; i < 3000; ++i) world.step();  // drive into the can and push it
  caster.sync(world);
  const Eigen::Vector3d can = world.body_state("can_1").pose.translation();
  EXPECT_GT(can.x(), 0.7);
  EXPECT_NEAR(caster.cast({Eigen::Vector3f(static_cast<float>(can.x()) - 1.0f, static_cast<float>(can.y()), 0.06f), Eigen::Vector3f::UnitX(), 5}).range_m,
              1.0f - 0.033f, 2e-3f);
}

TEST(RayCaster, AMovedBodyIsWhereItIsNowForEveryRayWhetherOrNotTheRayPassedNearItBefore) {
  // sync() holds a moved body back from Embree until a ray may pass near
  // it, where it was or where it is: each ray must still see it where it is.
  const Kitchen k;
  World world(k.world, nullptr, {});
  RayCaster caster(world, {});
  const Eigen::Vector3d was = world.body_state("can_1").pose.translation();
  const auto along_x_through = [](const Eigen::Vector3d& p) {
    return Ray{Eigen::Vector3f(static_cast<float>(p.x()) - 0.5f, static_cast<float>(p.y()), 0.06f), Eigen::Vector3f::UnitX(), 0.6f};
  };
  const auto hits_can = [&](const Ray& r) {
    const RayHit h = caster.cast(r);
    return h.hit() && world.bodies()[static_cast<std::size_t>(h.body)].name == "can_1";
  };
  ASSERT_TRUE(hits_can(along_x_through(was)));
  Eigen::Isometry3d moved = world.body_state("can_1").pose;
  moved.translation() += Eigen::Vector3d(0.0, 0.4, 0.0);
  for (int i = 0; i < 2; ++i) {
    world.set_body_pose("can_1", moved);
    world.step();
    caster.sync(world);
    // A ray far from both places first: it hands nothing over.
    (void)caster.cast({Eigen::Vector3f(0, 0, 2.0f), Eigen::Vector3f::UnitZ(), 1.0f});
    moved.translation() += Eigen::Vector3d(0.0, 0.4, 0.0);
  }
  const Eigen::Vector3d now = world.body_state("can_1").pose.translation();
  ASSERT_GT((now - was).norm(), 0.7);
  EXPECT_FALSE(hits_can(along_x_through(was)));  // where Embree last had it: gone
  EXPECT_TRUE(hits_can(along_x_through(now)));
  // And a ray only where it is now, after it moved again.
  world.set_body_pose("can_1", Eigen::Translation3d(0.0, -0.4, 0.0) * world.body_state("can_1").pose);
  world.step();
  caster.sync(world);
  EXPECT_TRUE(hits_can(along_x_through(world.body_state("can_1").pose.translation())));
}

TEST(RayCaster, SameHitsForOneAndTwoThreads) {
  const Kitchen k;
  const World world(k.world, nullptr, {});
  RayCaster caster(world, {});
  const auto rays = kitchen_rays();
  std::vector<RayHit> one(rays.size()), two(rays.size());
  caster.cast(rays, one, 1);
  caster.cast(rays, two, 2);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(one[i].body, two[i].body);
    ASSERT_EQ(std::memcmp(&one[i].range_m, &two[i].range_m, sizeof(float)), 0);
    ASSERT_EQ(one[i].normal, two[i].normal);
  }
}

TEST(RayCaster, LeavesEveryCoreToTheCasts) {
  // An Embree device made with "threads=1" caps TBB for the whole process,
  // which silently serialised the two-thread casts.
  const Kitchen k;
  const World world(k.world, nullptr, {});
  RayCaster caster(world, {});
  EXPECT_EQ(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism),
            static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()));
}

}  // namespace
}  // namespace sim
