// The assertions of the viewpoint family (issue 13): ends_at (the pose at
// the end, position and heading), ends_at_viewpoint (paper 2 sec. 5's
// viewpoint from the body's true geometry, in the start or the selection
// frame) and targets (the stack's committed target), on runs whose motion
// is known and with a scripted probe standing in for the stack.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../src/body_extent.h"
#include "config/load_error.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

using ::testing::HasSubstr;

// A box whose true extent is x [-1.1, -0.9], y [-0.1, 0.3] (behind the
// start), a can ahead, and a cylinder on its own: paper 2's viewpoint from
// the start pose is then (-1.0 + 0.2 + 0.6, 0.1) = (-0.2, 0.1), facing the
// origin (yaw atan2(-0.1, 0.2) = -0.464 rad), 0.224 m from the start.
constexpr const char* kViewpointWorld = R"(name: viewpoint_assertions
floor: {size: [8, 8]}
bodies:
  - {name: crate, static: true, pose: {xyz: [-1.0, 0.1, 0.2]}, shapes: [{box: [0.2, 0.4, 0.4]}]}
  - {name: can, static: true, pose: {xyz: [1.5, -1.0, 0.2]}, shapes: [{cylinder: {radius: 0.1, length: 0.4}}]}
  - {name: bin, static: true, pose: {xyz: [2.0, 2.0, 0.2], rpy: [0, 0, 0.7]}, shapes: [{cylinder: {radius: 0.15, length: 0.4}}]}
)";

// Reports what the test scripts: a committed target (odom = world here:
// the start is the origin) that changes at `switch_at_s`, and a selection pose.
class ScriptedTargetProbe : public StackProbe {
 public:
  const World* world = nullptr;
  std::optional<Eigen::Vector3d> before, after;  // the target before and after the switch (odom, m)
  double switch_at_s = 1e9;
  std::optional<drivers::Pose2D> selected_at;  // (odom)

  bool reports_target() const override { return true; }
  std::optional<Eigen::Vector3d> committed_target() const override {
    return drivers::ns_to_seconds(world->time_ns()) < switch_at_s ? before : after;
  }
  std::optional<drivers::Pose2D> target_selected_at() const override { return selected_at; }
};

class ViewpointAssertions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("viewpoint_assertions");
    test::write_file(dir_, "w.yaml", kViewpointWorld);
  }
  Scenario scenario(const std::string& assertion, double linear = 0.0, double duration = 0.5) {
    const auto path = test::write_file(dir_, "s.yaml",
                                       "name: vp\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\nseed: 1\nduration: " +
                                           std::to_string(duration) + "\ntask: {velocity: {linear: " + std::to_string(linear) +
                                           "}}\nassertions:\n  - " + assertion + "\n");
    return load_scenario(path, test::repo_resolver());
  }
  // One run; with `probe`, attached as the stack's (a blind base otherwise).
  RunResult run(const Scenario& s, ScriptedTargetProbe* probe = nullptr) {
    RunOptions options;
    if (probe != nullptr) {
      options.attach_stack = [probe](Scheduler*, SimSensors*, const World& world) {
        probe->world = &world;
        return StackAttachment{{}, probe, {}, {}};
      };
    }
    return run_scenario(s, options);
  }
  AssertionResult judge(const std::string& assertion, double linear = 0.0, double duration = 0.5, ScriptedTargetProbe* probe = nullptr) {
    const RunResult r = run(scenario(assertion, linear, duration), probe);
    EXPECT_EQ(r.assertions.size(), 1u);
    return r.assertions.at(0);
  }
  std::string load_error(const std::string& assertion) {
    return test::expect_load_error([&] { scenario(assertion); }).what();
  }
  std::filesystem::path dir_;
};

TEST_F(ViewpointAssertions, BodyExtentIsTheShapesProjectedOnTheFramesAxes) {
  const Scenario s = scenario("never_falls: {}");
  ScenarioRunner runner(s);
  const World& w = runner.world();
  const Eigen::AlignedBox2d a = body_extent_in_frame(w, "crate", {});
  EXPECT_NEAR(a.min().x(), -1.1, 1e-6);
  EXPECT_NEAR(a.max().y(), 0.3, 1e-6);
  // Seen from a pose facing -x at (1, 0): x is 1 - world x, y is -world y.
  const Eigen::AlignedBox2d b = body_extent_in_frame(w, "crate", {1.0, 0.0, std::numbers::pi});
  EXPECT_NEAR(b.min().x(), 1.9, 1e-6);
  EXPECT_NEAR(b.max().x(), 2.1, 1e-6);
  EXPECT_NEAR(b.min().y(), -0.3, 1e-6);
  // A cylinder is round whichever way it is turned (64 rim points: within 0.12% of the radius).
  const Eigen::AlignedBox2d c = body_extent_in_frame(w, "bin", {0.0, 0.0, 0.3});
  EXPECT_NEAR(c.max().x() - c.min().x(), 0.3, 0.3 * 0.0012);
  EXPECT_NEAR(c.max().y() - c.min().y(), 0.3, 0.3 * 0.0012);
  EXPECT_THROW(body_extent_in_frame(w, "no_such_body", {}), std::invalid_argument);
}

TEST_F(ViewpointAssertions, EndsAtHoldsForARobotThatIsThereAtTheEnd) {
  const RunResult r = run(scenario("ends_at: {x: 0, y: 0, yaw: 0, tolerance: 0.05, yaw_tolerance: 0.1}"));
  ASSERT_EQ(r.assertions.size(), 1u);
  EXPECT_TRUE(r.assertions[0].passed) << r.assertions[0].message;
  EXPECT_THAT(r.assertions[0].message, HasSubstr("ended at the pose (0.000, 0.000, yaw 0.000)"));
  EXPECT_EQ(r.assertions[0].at_ns, 500 * drivers::kNsPerMillisecond);  // decided at the end
  // A goal: its first arrival is the execution time.
  EXPECT_GE(r.goal_time_ns, 0);
  EXPECT_LE(r.goal_time_ns, 20 * drivers::kNsPerMillisecond);
}

TEST_F(ViewpointAssertions, EndsAtFailsARobotThatGotThereAndLeft) {
  const AssertionResult r = judge("ends_at: {x: 0, y: 0, tolerance: 0.1}", 0.3, 2.0);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("reached the pose (0.000, 0.000, yaw 0.000) and left it"));
}

TEST_F(ViewpointAssertions, EndsAtJudgesTheWrappedHeading) {
  // Facing +x; a pose at yaw 2 pi - 0.05 is 0.05 rad off after wrapping, yaw pi is pi off.
  EXPECT_TRUE(judge("ends_at: {x: 0, y: 0, yaw: 6.2332, yaw_tolerance: 0.1}").passed);
  const AssertionResult r = judge("ends_at: {x: 0, y: 0, yaw: 3.14159, yaw_tolerance: 0.5}");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("never at the pose (0.000, 0.000, yaw 3.142): the run ended 0.000 m, 3.142 rad off"));
}

TEST_F(ViewpointAssertions, EndsAtLoadErrorsNameTheField) {
  EXPECT_THAT(load_error("ends_at: {y: 0}"), HasSubstr("s.yaml:8: field 'assertions[0].ends_at.x': required field is missing"));
  EXPECT_THAT(load_error("ends_at: {x: 0, y: 0, yaw_tolerance: 0.2}"),
              HasSubstr("field 'assertions[0].ends_at.yaw_tolerance': expected a 'yaw' for the heading tolerance to apply to"));
  EXPECT_THAT(load_error("ends_at: {x: 0, y: 0, tolerance: -1}"), HasSubstr("field 'assertions[0].ends_at.tolerance'"));
  EXPECT_THAT(load_error("ends_at: {x: 0, y: 0, within: 3}"), HasSubstr("ends_at.within"));
}

TEST_F(ViewpointAssertions, EndsAtIsRefusedWithEndOnGoal) {
  const auto path = test::write_file(dir_, "eog.yaml",
                                     "name: vp\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\nseed: 1\nduration: 1\n"
                                     "end_on_goal: true\nassertions:\n  - reaches_goal: {x: 0, y: 0}\n  - ends_at: {x: 0, y: 0}\n");
  const config::LoadError e = test::expect_load_error([&] { load_scenario(path, test::repo_resolver()); });
  EXPECT_THAT(e.what(), HasSubstr("field 'end_on_goal': expected no end_on_goal with 'ends_at' (line 9)"));
}

TEST_F(ViewpointAssertions, EndsAtViewpointFromTheStartIsThePapersFormulaOnTheTrueGeometry) {
  const AssertionResult r = judge("ends_at_viewpoint: {body: crate}");
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("ended at the viewpoint behind 'crate' seen from the start (-0.200, 0.100, yaw -0.464), 0.224 m, 0.464 rad off"));
  // The same pose fails a tighter heading tolerance, and a larger standoff moves it away.
  const AssertionResult tight = judge("ends_at_viewpoint: {body: crate, yaw_tolerance: 0.4}");
  EXPECT_FALSE(tight.passed);
  EXPECT_THAT(tight.message, HasSubstr("never at the viewpoint behind 'crate'"));
  const AssertionResult far = judge("ends_at_viewpoint: {body: crate, standoff: 1.2}");
  EXPECT_FALSE(far.passed);
  EXPECT_THAT(far.message, HasSubstr("(0.400, 0.100, yaw"));
}

TEST_F(ViewpointAssertions, EndsAtViewpointFromTheSelectionUsesThePoseTheStackReports) {
  ScriptedTargetProbe probe;
  probe.selected_at = drivers::Pose2D{};  // at the start: the start's viewpoint
  EXPECT_TRUE(judge("ends_at_viewpoint: {body: crate, from: selection}", 0.0, 0.5, &probe).passed);
  // Selected facing -x: the crate is 1 m ahead, its viewpoint beyond it, 1.8 m away in the world.
  probe.selected_at = drivers::Pose2D{0.0, 0.0, std::numbers::pi};
  const AssertionResult r = judge("ends_at_viewpoint: {body: crate, from: selection}", 0.0, 0.5, &probe);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("seen from the selection pose (0.000, 0.000, yaw 3.142) (-1.800, 0.100, yaw -0.055)"));
  probe.selected_at.reset();
  const AssertionResult none = judge("ends_at_viewpoint: {body: crate, from: selection}", 0.0, 0.5, &probe);
  EXPECT_FALSE(none.passed);
  EXPECT_THAT(none.message, HasSubstr("the stack never reported selecting a target"));
}

TEST_F(ViewpointAssertions, EndsAtViewpointFromTheSelectionNeedsAStackThatReportsIt) {
  const AssertionResult r = judge("ends_at_viewpoint: {body: crate, from: selection}");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("the stack reports no target selection"));
  EXPECT_EQ(r.at_ns, 0);  // at once
}

TEST_F(ViewpointAssertions, EndsAtViewpointLoadErrorsNameTheField) {
  EXPECT_THAT(load_error("ends_at_viewpoint: {body: crates}"),
              HasSubstr("field 'assertions[0].ends_at_viewpoint.body': expected the name of a body in the world"));
  EXPECT_THAT(load_error("ends_at_viewpoint: {body: crate, from: goal}"),
              HasSubstr("s.yaml:8: field 'assertions[0].ends_at_viewpoint.from': expected start or selection, got 'goal'"));
  EXPECT_THAT(load_error("ends_at_viewpoint: {body: crate, standoff: -0.1}"), HasSubstr("ends_at_viewpoint.standoff"));
  EXPECT_THAT(load_error("ends_at_viewpoint: {crate}"), HasSubstr("ends_at_viewpoint"));
}

TEST_F(ViewpointAssertions, TargetsHoldsWhenTheCommittedTargetIsTheBody) {
  ScriptedTargetProbe probe;
  probe.before = Eigen::Vector3d(-1.0, 0.05, 0.2);  // the crate's true centre is (-1.0, 0.1)
  probe.after = probe.before;
  const AssertionResult r = judge("targets: {body: crate, tolerance: 0.1, by: 0.3}", 0.0, 0.5, &probe);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("targeted 'crate' 0.050 m from its true centre"));
}

TEST_F(ViewpointAssertions, TargetsFailsAStackThatSwitchesToAnotherObject) {
  ScriptedTargetProbe probe;
  probe.before = Eigen::Vector3d(-1.0, 0.1, 0.2);
  probe.after = Eigen::Vector3d(1.5, -1.0, 0.2);  // the can
  probe.switch_at_s = 0.3;
  const AssertionResult r = judge("targets: {body: crate, by: 0.2}", 0.0, 0.5, &probe);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("but the last target reported was 2.731 m from it"));
}

TEST_F(ViewpointAssertions, TargetsFailsAWrongOrMissingTargetByTheDeadline) {
  ScriptedTargetProbe probe;
  probe.before = Eigen::Vector3d(1.5, -1.0, 0.2);  // the can, not the crate
  const AssertionResult wrong = judge("targets: {body: crate, by: 0.3}", 0.0, 0.5, &probe);
  EXPECT_FALSE(wrong.passed);
  EXPECT_THAT(wrong.message, HasSubstr("by the deadline the committed target came no closer than 2.731 m to 'crate' (tolerance 0.100 m)"));
  probe.before.reset();
  const AssertionResult none = judge("targets: {body: crate, by: 0.3}", 0.0, 0.5, &probe);
  EXPECT_FALSE(none.passed);
  EXPECT_THAT(none.message, HasSubstr("the stack committed to no target by the deadline"));
  const AssertionResult blind = judge("targets: {body: crate}");
  EXPECT_FALSE(blind.passed);
  EXPECT_THAT(blind.message, HasSubstr("the stack reports no committed target"));
}

TEST_F(ViewpointAssertions, TargetsLoadErrorsNameTheField) {
  EXPECT_THAT(load_error("targets: {body: crate, tolerance: 0}"), HasSubstr("field 'assertions[0].targets.tolerance'"));
  EXPECT_THAT(load_error("targets: {body: crate, by: 9}"),
              HasSubstr("field 'assertions[0].targets.by': expected a time within the scenario's duration"));
  EXPECT_THAT(load_error("targets: {tolerance: 0.1}"), HasSubstr("field 'assertions[0].targets.body': required field is missing"));
  EXPECT_THAT(load_error("targets: {body: crate, within: 1}"), HasSubstr("targets.within"));
}

}  // namespace
}  // namespace sim
