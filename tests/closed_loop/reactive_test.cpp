// Closed-loop experiments with the first paper's reactive stack (section 5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reactive_loop.h"
#include "testing/sensor_scenes.h"
#include "sim/world_model.h"
#include "testing/test_paths.h"

namespace nodsim_test {
namespace {

sim::WorldModel load(const std::string& name) {
  return sim::load_world(sim::test::source_dir() / "worlds" / name, sim::test::repo_resolver());
}

// The first paper's Figure 8: an arena bounded by walls with the exit in the
// opposite corner, small objects on the floor, the robot told to go straight.
sim::WorldModel figure8_arena() {
  sim::WorldModel w = sim::test::empty_room();
  const auto wall = [&](const char* name, Eigen::Vector3d c, Eigen::Vector3d size) { sim::test::add_box(&w, name, c, size, "grey"); };
  wall("wall_south", {2.0, -0.05, 0.4}, {4.2, 0.1, 0.8});
  wall("wall_west", {-0.05, 1.25, 0.4}, {0.1, 2.6, 0.8});
  wall("wall_east", {4.05, 1.25, 0.4}, {0.1, 2.6, 0.8});
  wall("wall_north", {1.6, 2.55, 0.4}, {3.2, 0.1, 0.8});  // the exit: x from 3.2 to 4.0
  sim::test::add_cylinder(&w, "can_1", {1.6, 0.62, 0.0605}, 0.033, 0.12, "grey", true);
  sim::test::add_cylinder(&w, "can_2", {2.5, 0.5, 0.0605}, 0.033, 0.12, "grey", true);
  sim::test::add_cylinder(&w, "can_3", {3.3, 0.7, 0.0605}, 0.033, 0.12, "grey", true);
  return w;
}

bool touched_a_can(const ReactiveLoop& loop) {
  for (const auto& b : loop.touched()) {
    if (b.rfind("can_", 0) == 0) return true;
  }
  return false;
}

TEST(Figure8, With3DPerceptionTheRobotTouchesNoCanAndLeavesThroughTheExit) {
  ReactiveLoop loop(figure8_arena(), {{0.5, 0.6, 0.0}, 0.0}, true);
  loop.go(0.3);
  const bool out = loop.run_until(90.0, [&] { return loop.position().y() > 2.8; });
  EXPECT_TRUE(out) << "stuck at " << loop.position().transpose();
  EXPECT_FALSE(touched_a_can(loop));
  for (const auto& b : loop.touched()) ADD_FAILURE() << "touched " << b;
}

TEST(Figure8, With2DPerceptionTheRobotHitsTheCans) {
  ReactiveLoop loop(figure8_arena(), {{0.5, 0.6, 0.0}, 0.0}, false);
  loop.go(0.3);
  loop.run_until(90.0, [&] { return loop.position().y() > 2.8; });
  EXPECT_TRUE(touched_a_can(loop));  // the level scanner never sees them (section 2)
}

TEST(Tables, TheRobotPassesUnderTheHighTable) {
  ReactiveLoop loop(load("living_room.yaml"), {{-1.5, -1.2, 0.0}, 0.0}, true);
  loop.go(0.3);
  const bool through = loop.run_until(20.0, [&] { return loop.position().x() > 1.5; });
  EXPECT_TRUE(through) << "at " << loop.position().transpose();
  EXPECT_FALSE(loop.touched().count("high_table"));
}

TEST(Tables, TheRobotDoesNotEnterUnderTheLowCouchTable) {
  // Straight at the couch table's long side (top 0.38-0.42 m: below the
  // robot's top, above the level scan plane).
  ReactiveLoop loop(load("living_room.yaml"), {{0.8, -0.6, std::numbers::pi / 2}, 0.0}, true);
  loop.go(0.3);
  double closest = 1e9;
  loop.run_until(12.0, [&] {
    closest = std::min(closest, 0.7 - loop.position().y());  // the table's near edge is at y = 0.7
    return false;
  });
  EXPECT_FALSE(loop.touched().count("couch_table"));
  EXPECT_GT(closest, 0.23);  // the front (0.23 m ahead of base_link) never reached under the top
}

TEST(Stairs, TheRobotStopsBeforeTheDescendingStair) {
  ReactiveLoop loop(load("hall.yaml"), {{1.2, 0.0, 0.0}, 0.0}, true, 1, {"hall_floor"});
  loop.go(0.3);
  double closest_front_to_edge = 1e9;
  loop.run_until(12.0, [&] {
    const Eigen::Isometry3d pose = loop.world().robot_state().pose;
    // The robot's front corners' distance to the edge at x = 3.0.
    for (const double side : {-0.19, 0.19}) {
      const Eigen::Vector3d corner = pose * Eigen::Vector3d(0.23, side, 0.0);
      closest_front_to_edge = std::min(closest_front_to_edge, 3.0 - corner.x());
    }
    return false;
  });
  EXPECT_GT(loop.min_z, -0.02);  // never fell
  EXPECT_GT(closest_front_to_edge, 0.1);
  EXPECT_LT(closest_front_to_edge, 0.5);
}

TEST(Drawers, ADrawerOpenedInFrontOfTheDrivingRobotIsAvoided) {
  sim::WorldModel w = load("kitchen.yaml");
  ReactiveLoop loop(w, {{0.6, 0.0, 0.0}, 0.0}, true);
  loop.go(0.3);
  loop.run_until(2.0, [] { return false; });  // driving toward the closed drawer
  loop.world().set_joint_target("cabinet", "drawer_joint", 0.40);
  loop.run_until(10.0, [] { return false; });
  EXPECT_FALSE(loop.touched().count("cabinet/drawer"));
  EXPECT_FALSE(loop.touched().count("cabinet/carcass"));
}

}  // namespace
}  // namespace nodsim_test
