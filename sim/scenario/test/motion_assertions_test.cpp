// The assertions that make a scenario fail a robot that does not move
// (progress), that state any edge (never_crosses), that are decided when
// a region is reached (reaches) and that read the stack's status
// (stack_status), on blind runs whose motion is known.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/load_error.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

using ::testing::HasSubstr;

class MotionAssertions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("motion_assertions");
    test::write_file(dir_, "w.yaml", "name: open\nfloor: {size: [12, 12]}\n");
  }
  // A blind robot at the origin, heading +x, driven by (linear, angular) for `duration` s.
  AssertionResult run(const std::string& assertion, double linear, double angular = 0.0, double duration = 3.0) {
    const auto path = test::write_file(
        dir_, "s.yaml",
        "name: motion\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\nseed: 1\nduration: " + std::to_string(duration) +
            "\ntask: {velocity: {linear: " + std::to_string(linear) + ", angular: " + std::to_string(angular) + "}}\n" +
            "assertions:\n  - " + assertion + "\n");
    const Scenario s = load_scenario(path, test::repo_resolver());
    const RunResult r = run_scenario(s);
    EXPECT_EQ(r.assertions.size(), 1u);
    return r.assertions.at(0);
  }
  std::string load_error(const std::string& assertion) {
    return test::expect_load_error([&] { run("never_falls: {}\n  - " + assertion, 0.0, 0.0, 0.1); }).what();
  }
  std::filesystem::path dir_;
};

TEST_F(MotionAssertions, ProgressHoldsForARobotThatDrives) {
  const AssertionResult r = run("progress: {min_distance: 0.5, within: 3}", 0.3);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("base_link travelled"));
  EXPECT_LT(r.at_ns, 3 * drivers::kNsPerSecond);  // decided when the distance was reached, not at the end
}

TEST_F(MotionAssertions, ProgressFailsARobotThatNeverMoves) {
  const AssertionResult r = run("progress: {min_distance: 0.1}", 0.0);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("travelled only 0.000 m by the deadline (at least 0.100 m asked)"));
}

TEST_F(MotionAssertions, TurningOnTheSpotIsNoProgress) {
  const AssertionResult r = run("progress: {min_distance: 0.1}", 0.0, 1.0);
  EXPECT_FALSE(r.passed) << r.message;
}

TEST_F(MotionAssertions, ProgressTooLateFailsAtTheDeadline) {
  // 0.3 m/s covers 0.5 m only after about 1.7 s.
  const AssertionResult r = run("progress: {min_distance: 0.5, within: 1}", 0.3);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.at_ns, drivers::kNsPerSecond);
}

TEST_F(MotionAssertions, ReachesIsDecidedWhenTheRobotEntersAndHoldsAfterItLeaves) {
  // 0.3 m/s enters x >= 0.5 after about 1.9 s and leaves x <= 1.0 after
  // about 3.5 s; the run goes on to 6 s.
  const AssertionResult r = run("reaches: {min: [0.5, -0.5], max: [1.0, 0.5], by: 3}", 0.3, 0.0, 6.0);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("base_link entered [0.500, 1.000] x [-0.500, 0.500]"));
  EXPECT_LT(r.at_ns, 3 * drivers::kNsPerSecond);
}

TEST_F(MotionAssertions, ReachesTooLateFailsAtItsDeadline) {
  const AssertionResult r = run("reaches: {min: [0.5, -0.5], max: [1.0, 0.5], by: 1}", 0.3);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("did not enter [0.500, 1.000] x [-0.500, 0.500] by the deadline at t=1.000 s"));
  EXPECT_EQ(r.at_ns, drivers::kNsPerSecond);
}

TEST_F(MotionAssertions, NeverCrossesCatchesAnObliqueSegment) {
  // A line at 45 degrees across the path: the front-left corner reaches it
  // first, with base_link still short of the line.
  const AssertionResult r = run("never_crosses: {from: [0.6, 1.0], to: [1.6, 0.0]}", 0.3, 0.0, 6.0);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("footprint reached the segment (0.600, 1.000)-(1.600, 0.000)"));
  // A corner, not base_link: base_link would reach the line at x = 1.6 only after about 5.5 s.
  EXPECT_LT(r.at_ns, 5 * drivers::kNsPerSecond);
}

TEST_F(MotionAssertions, NeverCrossesHoldsForASegmentBesideThePath) {
  const AssertionResult r = run("never_crosses: {from: [0.0, 0.6], to: [3.0, 0.6]}", 0.3);
  EXPECT_TRUE(r.passed) << r.message;
}

TEST_F(MotionAssertions, NeverCrossesRefusesASegmentTheRobotStandsOn) {
  EXPECT_THAT(load_error("never_crosses: {from: [0, -1], to: [0, 1]}"),
              HasSubstr("a segment the robot's footprint does not start on"));
}

TEST_F(MotionAssertions, StackStatusNeedsAStackThatReportsOne) {
  const AssertionResult r = run("stack_status: {is: blocked}", 0.0, 0.0, 0.2);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("the stack reports no status"));
}

}  // namespace
}  // namespace sim
