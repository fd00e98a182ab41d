// Scenario assertions: every kind loads and validates, and the monitor
// decides them from the simulated run (real Bullet, the real robot).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/load_error.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"
#include "lane_world.h"

namespace sim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string scenario_text(const std::string& tail) {
  return "name: lane\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\nseed: 1\nduration: 6\n"
         "task: {velocity: {linear: 0.3}}\n" + tail;
}

class Assertions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("assertions");
    test::write_file(dir_, "w.yaml", kLaneWorld);
  }
  Scenario load(const std::string& tail) {
    return load_scenario(test::write_file(dir_, "s.yaml", scenario_text(tail)), test::repo_resolver());
  }
  std::string error(const std::string& tail) {
    SCOPED_TRACE(tail);
    return test::expect_load_error([&] { load(tail); }).what();
  }
  std::filesystem::path dir_;
};

TEST_F(Assertions, EveryKindLoads) {
  const Scenario s = load(R"(events: [{at: 1, name: go, move: {body: can, velocity: [0.1, 0], duration: 1}}]
snapshots: [{name: a, camera: top, at: 1}, {name: b, camera: chase, on: go}]
assertions:
  - no_contact: {}
  - no_contact: {with: [box]}
  - touches: {any_of: box}
  - min_clearance: {to: box, distance: 0.1}
  - never_falls: {}
  - stops_before_edge: {from: [1.35, -1], to: [1.35, 1], min: 0.05, max: 0.5}
  - passes_under: {body: box}
  - reaches_goal: {x: 1, y: 0, within: 5}
  - detects: {body: can, tolerance: 0.05, by: 4}
  - obstacle_at: {x: 1.35, y: 0, by: 3}
  - visible: {body: box, camera: chase, min_pixels: 50, at: 2}
  - not_visible: {body: can, camera: stereo_left}
  - final_pose_in: {min: [0, -1], max: [2, 1]}
  - never_enters: {min: [2, -1], max: [3, 1]}
  - moved: {body: can, min_distance: 0.05}
)");
  ASSERT_EQ(s.assertions.size(), 15u);
  EXPECT_EQ(s.assertions[0].kind, "no_contact");
  EXPECT_EQ(s.assertions[0].line, 10);
  EXPECT_EQ(std::any_cast<const ReachesGoal&>(s.assertions[7].check).within_ns, 5 * drivers::kNsPerSecond);
  EXPECT_FALSE(std::any_cast<const Visible&>(s.assertions[11].check).visible);
  EXPECT_EQ(s.snapshots[1].on_event, "go");
  EXPECT_EQ(s.floors, std::vector<std::string>{"floor"});
}

TEST_F(Assertions, BadAssertionsNameTheFieldAndWhatWasExpected) {
  EXPECT_THAT(error("assertions: [{no_such_check: {}}]\n"), AllOf(HasSubstr("s.yaml:7"), HasSubstr("known assertion"), HasSubstr("no_such_check")));
  EXPECT_THAT(error("assertions: [{no_contact: {with: [sofa]}}]\n"), AllOf(HasSubstr("no_contact.with[0]"), HasSubstr("box, can"), HasSubstr("'sofa'")));
  EXPECT_THAT(error("assertions: [{reaches_goal: {x: 1, y: 0, within: 9}}]\n"), AllOf(HasSubstr("within"), HasSubstr("duration")));
  EXPECT_THAT(error("assertions: [{min_clearance: {to: box}}]\n"), AllOf(HasSubstr("min_clearance.distance"), HasSubstr("missing")));
  EXPECT_THAT(error("assertions: [{final_pose_in: {min: [1, 1], max: [0, 2]}}]\n"), HasSubstr("above and right"));
  EXPECT_THAT(error("assertions: [{no_contact: {}, never_falls: {}}]\n"), HasSubstr("mapping with one key"));
  EXPECT_THAT(error("snapshots: [{name: a, camera: top, on: nothing}]\n"), AllOf(HasSubstr("snapshots[0].on"), HasSubstr("event of this scenario")));
  EXPECT_THAT(error("snapshots: [{name: ../a, camera: top, at: 1}]\n"), HasSubstr("file stem"));
  EXPECT_THAT(error("events: [{at: 1, move: {body: box, velocity: [1, 0], duration: 1}}]\n"), AllOf(HasSubstr("move.body"), HasSubstr("static")));
  EXPECT_THAT(error("trials: {seeds: [1, 2]}\n"), HasSubstr("assertions to judge each trial"));
  EXPECT_THAT(error("family: kitchens\n"), AllOf(HasSubstr("family"), HasSubstr("tables, drawers")));
  EXPECT_THAT(error("end_on_goal: true\nassertions: [{no_contact: {}}]\n"), HasSubstr("reaches_goal"));
}

TEST_F(Assertions, AGoalTaskNeedsAStack) {
  const auto path = test::write_file(dir_, "g.yaml", "name: g\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\nseed: 1\nduration: 1\ntask: {goal: {x: 1, y: 0}}\n");
  try {
    load_scenario(path, test::repo_resolver());
    FAIL() << "a goal without a stack loaded";
  } catch (const config::LoadError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("task"), HasSubstr("need a 'stack'")));
  }
}

// Blind at 0.3 m/s into the box: contact at about 4 s.
TEST_F(Assertions, TheMonitorDecidesFromTheRun) {
  const Scenario s = load(R"(events: [{at: 0.5, move: {body: can, velocity: [0, -0.3], duration: 1}}]
assertions:
  - no_contact: {with: [box]}
  - touches: {any_of: [box]}
  - min_clearance: {to: box, distance: 0.2}
  - never_falls: {}
  - final_pose_in: {min: [0.8, -0.5], max: [1.4, 0.5]}
  - reaches_goal: {x: 1.0, y: 0, tolerance: 0.1, within: 5}
  - moved: {body: can, min_distance: 0.25}
  - never_enters: {min: [-2, -2], max: [-1, 2]}
  - passes_under: {body: box}
  - stops_before_edge: {from: [1.2, -1], to: [1.2, 1], min: 0.0, max: 0.5}
)");
  std::vector<std::string> snapshots;
  std::vector<AssertionFigure> drawn;  // what each failure snapshot was asked to draw
  RunOptions options;
  options.make_snapshot_hooks = [&](const World&) {
    SnapshotHooks h;
    h.snapshot = [&](const std::string& name, const std::string&, const AssertionFigure* failed) {
      snapshots.push_back(name);
      if (failed != nullptr) drawn.push_back(*failed);
      return name + ".png";
    };
    return h;
  };
  const RunResult r = run_scenario(s, options);
  ASSERT_EQ(r.assertions.size(), 10u);
  const auto& a = r.assertions;
  EXPECT_FALSE(a[0].passed);
  EXPECT_THAT(a[0].message, AllOf(HasSubstr("touched 'box'"), HasSubstr("at t="), HasSubstr("robot at ("),
                                  HasSubstr("snapshot failure_no_contact_line9.png")));
  EXPECT_GT(a[0].at_ns, 3 * drivers::kNsPerSecond);
  EXPECT_LT(a[0].at_ns, 5 * drivers::kNsPerSecond);
  EXPECT_TRUE(a[1].passed) << a[1].message;
  EXPECT_FALSE(a[2].passed);
  EXPECT_LT(a[2].at_ns, a[0].at_ns);  // closer than 0.2 m before touching
  EXPECT_TRUE(a[3].passed) << a[3].message;
  EXPECT_TRUE(a[4].passed) << a[4].message;  // stopped by the box
  EXPECT_TRUE(a[5].passed) << a[5].message;
  EXPECT_TRUE(a[6].passed) << a[6].message;  // 0.3 m/s for 1 s
  EXPECT_TRUE(a[7].passed) << a[7].message;
  EXPECT_FALSE(a[8].passed);
  EXPECT_THAT(a[8].message, HasSubstr("never passed under 'box'"));
  EXPECT_FALSE(a[9].passed);  // its front went 0.15 m past a line before the box
  EXPECT_THAT(a[9].message, HasSubstr("crossed the edge"));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(snapshots, ::testing::Contains("failure_no_contact_line9"));
  EXPECT_EQ(r.failures.size(), 4u);
  // Each result carries its geometry; a failure's snapshot was given it.
  EXPECT_EQ(a[0].figure.bodies, std::vector<std::string>{"box"});
  ASSERT_EQ(a[4].figure.regions.size(), 1u);
  EXPECT_EQ(a[4].figure.regions[0].size(), 4u);
  EXPECT_TRUE(a[4].figure.regions[0][2].isApprox(Eigen::Vector2d(1.4, 0.5)));
  ASSERT_EQ(a[5].figure.circles.size(), 1u);
  EXPECT_DOUBLE_EQ(a[5].figure.circles[0].radius_m, 0.1);
  EXPECT_FALSE(a[5].figure.circles[0].yaw_rad.has_value());  // any heading
  ASSERT_EQ(a[9].figure.segments.size(), 1u);
  EXPECT_TRUE(a[9].figure.segments[0][0].isApprox(Eigen::Vector2d(1.2, -1)));
  EXPECT_TRUE(a[3].figure.empty());  // never_falls has nothing to draw
  ASSERT_EQ(drawn.size(), 4u);
  EXPECT_EQ(drawn[0].bodies, std::vector<std::string>{"box"});
}

}  // namespace
}  // namespace sim
