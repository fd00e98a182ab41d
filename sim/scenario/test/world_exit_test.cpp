// Leaving the world ends the run (the robot's fall as a failure, another
// body's as an event), and a motionless run keeps the base still whatever
// it is told.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../src/out_of_world.h"
#include "config/load_error.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

using ::testing::HasSubstr;

// A 3 x 3 m floor slab (top at z = 0) and, beside it, a pit whose floor's top is at z = -0.5 m.
constexpr const char* kWorld = R"(name: island
floor: {size: [3, 3], center: [0, 0]}
bodies:
  - {name: pit_floor, static: true, pose: {xyz: [0, 4, -0.6]}, shapes: [{box: [3, 3, 0.2]}]}
  - {name: can, mass: 0.35, pose: {xyz: [0, -1, 0.0605]}, shapes: [{cylinder: {radius: 0.033, length: 0.12}}]}
)";

class WorldExit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("world_exit");
    test::write_file(dir_, "w.yaml", kWorld);
  }
  Scenario load(const std::string& tail, double linear = 0.6, double duration = 60.0) {
    const auto path = test::write_file(dir_, "s.yaml",
                                       "name: exit\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\n"
                                       "sensors: {laser: {enabled: false}, stereo: {enabled: false}}\nseed: 1\nduration: " +
                                           std::to_string(duration) + "\ntask: {velocity: {linear: " + std::to_string(linear) + "}}\n" + tail);
    return load_scenario(path, test::repo_resolver());
  }
  std::filesystem::path dir_;
};

TEST_F(WorldExit, TheLowestFloorIsTheLowestTopOfAStaticShape) {
  const Scenario s = load("");
  EXPECT_NEAR(s.lowest_floor_z_m, -0.5, 1e-9);
  EXPECT_DOUBLE_EQ(s.out_of_world_depth_m, 1.0);
  // A start floor below every shape is the lowest.
  EXPECT_NEAR(lowest_floor_z(*s.world, -2.0), -2.0, 1e-9);
}

TEST_F(WorldExit, ATurnedShapesHighestCornerIsItsTop) {
  WorldModel w;
  BodyModel b;
  b.name = "ramp";
  Shape box;
  box.geometry = Box{{2.0, 1.0, 0.2}};
  box.pose = Eigen::Isometry3d(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));  // tilted 0.5 rad about y
  b.shapes.push_back(box);
  w.bodies.push_back(b);
  EXPECT_NEAR(lowest_floor_z(w, 5.0), 1.0 * std::sin(0.5) + 0.1 * std::cos(0.5), 1e-9);
}

// Off the slab's east edge (x = 1.5) at 0.6 m/s: the robot falls and the
// run ends once base_link is 1 m below the pit's floor, long before 60 s.
// (Before, the run went on for 60 s, the robot falling all the while.)
TEST_F(WorldExit, TheRobotFallingOutOfTheWorldEndsTheRunWithAFailure) {
  const RunResult r = run_scenario(load("assertions:\n  - no_contact: {}\n"));
  EXPECT_FALSE(r.passed);
  EXPECT_LT(r.sim_time_ns, 5 * drivers::kNsPerSecond);
  EXPECT_EQ(r.left_world, "pioneer3dx");
  ASSERT_EQ(r.assertions.size(), 2u);
  const AssertionResult& fell = r.assertions[1];
  EXPECT_EQ(fell.kind, "stays_in_world");
  EXPECT_FALSE(fell.passed);
  EXPECT_THAT(fell.message, HasSubstr("the robot fell out of the world at t = "));
  EXPECT_THAT(fell.message, HasSubstr("(more than 1.000 m below the lowest floor, z = -0.500 m)"));
  EXPECT_EQ(fell.at_ns, r.sim_time_ns);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_THAT(r.failures.back(), HasSubstr("stays_in_world: the robot fell out of the world at t = "));
  ASSERT_FALSE(r.events.empty());
  EXPECT_THAT(r.events.back().text, HasSubstr("the robot fell out of the world"));
  EXPECT_THAT(r.events.back().text, HasSubstr("; the run ends"));
  // The assertions were judged as at a normal end.
  EXPECT_TRUE(r.assertions[0].passed) << r.assertions[0].message;
}

TEST_F(WorldExit, TheDepthIsAScenarioField) {
  const RunResult shallow = run_scenario(load("out_of_world_depth: 0.2\n"));
  const RunResult deep = run_scenario(load("out_of_world_depth: 3\n"));
  EXPECT_LT(shallow.sim_time_ns, deep.sim_time_ns);
  EXPECT_EQ(deep.left_world, "pioneer3dx");
  EXPECT_THAT(test::expect_load_error([&] { load("out_of_world_depth: -1\n"); }).what(),
              HasSubstr("field 'out_of_world_depth': expected a number in [0.01, 1000] m, got -1"));
}

// A can placed beyond the slab falls: an event, and the run ends there.
TEST_F(WorldExit, AnotherBodyFallingOutOfTheWorldIsAnEvent) {
  const RunResult r = run_scenario(load("events: [{at: 0.5, place: {body: can, pose: {xyz: [0, -3, 0.5]}}}]\n", 0.0));
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.left_world, "can");
  EXPECT_LT(r.sim_time_ns, 3 * drivers::kNsPerSecond);
  ASSERT_FALSE(r.events.empty());
  EXPECT_THAT(r.events.back().text, HasSubstr("body 'can' fell out of the world at t = "));
  EXPECT_TRUE(r.assertions.empty());
}

TEST_F(WorldExit, AMotionlessRunKeepsTheBaseStill) {
  RunOptions options;
  options.motionless = true;
  const std::string tail = "events: [{at: 1, command: {linear: 0.5, angular: 1.0}}]\nassertions:\n  - progress: {min_distance: 0.01}\n";
  const RunResult r = run_scenario(load(tail, 0.6, 4.0), options);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.sim_time_ns, 4 * drivers::kNsPerSecond);  // nothing fell
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_LT(r.trajectory.back().robot.pose.translation().head<2>().norm(), 1e-3);
  EXPECT_THAT(r.events.front().text, HasSubstr("motionless"));
}

}  // namespace
}  // namespace sim
