// Closed-loop experiments with the first paper's reactive stack (section 5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>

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
  double deepest = -1e9;  // how far a footprint corner got under the top (m; the top spans x 0.3-1.3 from y = 0.7)
  loop.run_until(12.0, [&] {
    for (const auto& c : loop.world().robot_footprint()) {
      if (c.x() > 0.3 && c.x() < 1.3) deepest = std::max(deepest, c.y() - 0.7);
    }
    return false;
  });
  EXPECT_FALSE(loop.touched().count("couch_table"));
  EXPECT_LT(deepest, 0.0);  // no corner ever under the top
  EXPECT_GT(deepest, -0.6);  // but it came near: the table stopped it, not a standstill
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

// Issue 12's failure classes, closed loop: the reactive behaviours of
// nav/reactive_avoidance.h at the robot's own speeds and angles.

// How far the footprint's corners got past the hall's descending edge (x = 3.0 m), at worst (m; negative: short of it).
struct EdgeWatch {
  double deepest = -1e9;
  double rest_gap = -1;        // the corners' distance from the edge when the robot first came to rest near it (m)
  double path_after_rest = 0;  // base_link's path length from then on (m)
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  void observe(const sim::World& world) {
    double nearest = -1e9;
    for (const auto& c : world.robot_footprint()) nearest = std::max(nearest, c.x() - 3.0);
    deepest = std::max(deepest, nearest);
    const Eigen::Vector2d at = world.robot_state().pose.translation().head<2>();
    if (rest_gap >= 0) path_after_rest += (at - last).norm();
    last = at;
    const double speed = world.robot_state().linear_velocity.head<2>().norm();
    if (rest_gap < 0 && nearest > -0.8 && speed < 0.005 && world.time_ns() > drivers::kNsPerSecond) rest_gap = -nearest;
  }
};

class FastTowardTheStair : public ::testing::TestWithParam<double> {};

TEST_P(FastTowardTheStair, StopsWithTheFootprintShortOfTheEdgeAndNeverCrossesIt) {
  // Asked for up to the robot's top speed (1.2 m/s), it starts braking early
  // enough: the old fixed distances stopped it with its front over the edge.
  ReactiveLoop loop(load("hall.yaml"), {{-1.5, 0.0, 0.0}, 0.0}, true, 3, {"hall_floor"});
  EdgeWatch edge;
  loop.loop.on_step([&](const sim::World& w) { edge.observe(w); });
  loop.go(GetParam());
  loop.run_until(20.0, [] { return false; });
  EXPECT_GT(loop.min_z, -0.02);
  EXPECT_LT(edge.deepest, 0.0) << "a corner crossed the edge at " << GetParam() << " m/s";
  EXPECT_GT(edge.rest_gap, 0.05) << "came to rest " << edge.rest_gap << " m from the edge";
  EXPECT_LT(edge.rest_gap, 0.6);
}

INSTANTIATE_TEST_SUITE_P(Speeds, FastTowardTheStair, ::testing::Values(0.6, 1.2));

struct Approach {
  double to_edge_deg;  // angle between the heading and the edge line
  double x_m, y_m;     // start, clear of the hall's south wall
};

void PrintTo(const Approach& a, std::ostream* os) { *os << a.to_edge_deg << " deg to the edge"; }

class ObliqueStair : public ::testing::TestWithParam<Approach> {};

TEST_P(ObliqueStair, ComesToRestBeforeTheEdgeTurnsAwayAndNeverCrossesIt) {
  // The drop approached at an angle to its edge (issue 12, class 3): the old
  // robot crept along the edge 9 cm from it for as long as the run lasted.
  // Map expiry is switched off here: the edge's points forgotten in the blind
  // zone (issue 12, class 4) are perception's part of the issue, and this
  // test is about the behaviours.
  const Approach a = GetParam();
  stack::ReactiveStackConfig config;
  config.maps.obstacle_map.max_transformations = 100000;
  ReactiveLoop loop(load("hall.yaml"), {{a.x_m, a.y_m, (90.0 - a.to_edge_deg) * std::numbers::pi / 180.0}, 0.0}, config, 5,
                    {"hall_floor"});
  EdgeWatch edge;
  loop.loop.on_step([&](const sim::World& w) { edge.observe(w); });
  loop.go(0.3);
  loop.run_until(30.0, [] { return false; });
  EXPECT_GT(loop.min_z, -0.02);
  EXPECT_LT(edge.deepest, 0.0) << "a corner crossed the edge";
  EXPECT_GT(edge.rest_gap, 0.0) << "never came to rest near the edge";
  // Then it goes on toward free space, or says it cannot.
  EXPECT_TRUE(edge.path_after_rest > 0.5 || loop.stack->status() == "blocked")
      << "moved " << edge.path_after_rest << " m after the stop, status " << loop.stack->status();
}

INSTANTIATE_TEST_SUITE_P(Angles, ObliqueStair,
                         ::testing::Values(Approach{15.0, 2.2, -1.6}, Approach{30.0, 1.8, -1.5}, Approach{50.0, 1.0, -1.0},
                                           Approach{60.0, 1.2, -1.0}));

TEST(Freeze, ACanJustOutsideTheWheelsNeitherFreezesNorIsHit) {
  // A can 3 cm outside the right wheel, inside the virtual corridor: the old
  // ramp ended at zero speed where the stop began and the robot crept at
  // about 1 cm/s in front of it (issue 12, class 1).
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_cylinder(&w, "can", {1.5, -(0.19 + 0.03 + 0.033), 0.0605}, 0.033, 0.12, "grey", true);
  ReactiveLoop loop(w, {{0.0, 0.0, 0.0}, 0.0}, true);
  loop.go(0.3);
  const bool on = loop.run_until(15.0, [&] { return loop.position().head<2>().norm() > 2.5; });
  EXPECT_TRUE(on) << "at " << loop.position().transpose() << ", status " << loop.stack->status();
  EXPECT_FALSE(loop.touched().count("can"));
}

TEST(DeadEnd, TheRobotStopsAndReportsBlocked) {
  // A dead-end corridor too narrow to turn in (the corners sweep 0.30 m
  // round base_link, the walls are 0.28 m from it): stop, try the turns,
  // back off, then report blocked through the stack's status.
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_box(&w, "wall_left", {0.75, 0.33, 0.4}, {2.5, 0.1, 0.8}, "grey");
  sim::test::add_box(&w, "wall_right", {0.75, -0.33, 0.4}, {2.5, 0.1, 0.8}, "grey");
  sim::test::add_box(&w, "wall_end", {2.05, 0.0, 0.4}, {0.1, 0.76, 0.8}, "grey");
  ReactiveLoop loop(w, {{0.3, 0.0, 0.0}, 0.0}, true);
  loop.go(0.3);
  const bool blocked = loop.run_until(40.0, [&] { return loop.stack->status() == "blocked"; });
  EXPECT_TRUE(blocked) << "status " << loop.stack->status() << " at " << loop.position().transpose();
  EXPECT_TRUE(loop.touched().empty());
  // It stays blocked while nothing changes, and stands still.
  loop.run_until(3.0, [] { return false; });
  EXPECT_EQ(loop.stack->status(), "blocked");
  EXPECT_DOUBLE_EQ(loop.stack->last_command().linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(loop.stack->last_command().angular_radps, 0.0);
}

}  // namespace
}  // namespace nodsim_test
