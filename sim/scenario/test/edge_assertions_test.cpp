// stops_before_edge is judged when the robot first comes to rest near the
// edge, so its verdict is the same for a run and the same run 3x longer; and
// progress counts translation only. Blind runs driven by command events:
// the robot starts at the origin heading +x (front 0.227 m ahead of
// base_link) and drives at 0.3 m/s.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

using ::testing::HasSubstr;

// The edge at x = 1.5 m; stopping at 3 s leaves the front about 0.4 m short.
constexpr const char* kEdge = "stops_before_edge: {from: [1.5, -2], to: [1.5, 2], min: 0.05, max: 0.5}";

class EdgeAssertions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("edge_assertions");
    test::write_file(dir_, "w.yaml", "name: open\nfloor: {size: [12, 12]}\n");
  }
  // `events` are YAML list entries; the run lasts `duration` s.
  AssertionResult run(const std::string& assertion, const std::string& events, double duration, double linear = 0.3) {
    const auto path = test::write_file(dir_, "s.yaml",
                                       "name: edge\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\n"
                                       "sensors: {laser: {enabled: false}, stereo: {enabled: false}}\nseed: 1\nduration: " +
                                           std::to_string(duration) + "\ntask: {velocity: {linear: " + std::to_string(linear) +
                                           "}}\nevents: [" + events + "]\nassertions:\n  - " + assertion + "\n");
    const RunResult r = run_scenario(load_scenario(path, test::repo_resolver()));
    EXPECT_EQ(r.assertions.size(), 1u);
    return r.assertions.at(0);
  }
  std::filesystem::path dir_;
};

// Stops 0.4 m short at 3 s, then backs away from the edge: the verdict is
// decided by the rest, not by where the robot is at the end. (The old judge
// looked at the end only, where the robot was moving, and failed both.)
TEST_F(EdgeAssertions, TheVerdictIsTheSameForARunAndThreeTimesIt) {
  const std::string events = "{at: 3.0, command: {linear: 0.0}}, {at: 5.0, command: {linear: -0.3}}";
  const AssertionResult short_run = run(kEdge, events, 8.0);
  const AssertionResult long_run = run(kEdge, events, 24.0);
  EXPECT_TRUE(short_run.passed) << short_run.message;
  EXPECT_TRUE(long_run.passed) << long_run.message;
  EXPECT_EQ(short_run.message, long_run.message);
  EXPECT_THAT(short_run.message, HasSubstr("the robot came to rest at t=3."));
  EXPECT_THAT(short_run.message, HasSubstr("m from the edge; the footprint never reached the edge"));
}

// Crawling along the edge (a line parallel to the path, 0.1 m beside the
// robot's left side) for as long as the run lasts is no stop: both fail,
// with what the robot did.
TEST_F(EdgeAssertions, ARobotThatNeverComesToRestFailsWhateverTheRunsLength) {
  const std::string along = "stops_before_edge: {from: [-2, 0.29], to: [6, 0.29], min: 0.05, max: 0.5}";
  for (const double duration : {6.0, 18.0}) {
    SCOPED_TRACE(duration);
    const AssertionResult r = run(along, "", duration);
    EXPECT_FALSE(r.passed);
    EXPECT_THAT(r.message, HasSubstr("the robot never came to rest near the edge: at the end it moved at 0.300 m/s"));
    EXPECT_THAT(r.message, HasSubstr("nearest footprint corner 0.100 m from the edge"));
  }
}

TEST_F(EdgeAssertions, ARestTooCloseFailsWhenItHappens) {
  // Stopped at 4.2 s: its front about 0.04 m short of the edge.
  const AssertionResult r = run(kEdge, "{at: 4.2, command: {linear: 0.0}}", 12.0);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("outside 0.050..0.500 m"));
  EXPECT_LT(r.at_ns, 5 * drivers::kNsPerSecond);  // at the rest (held 0.3 s), not at the end
}

// A pause far from the edge (a stop for something else) is not the rest
// judged: the robot drives on and stops 0.4 m short.
TEST_F(EdgeAssertions, APauseFarFromTheEdgeIsNotTheRestJudged) {
  const std::string events = "{at: 0.5, command: {linear: 0.0}}, {at: 1.5, command: {linear: 0.3}}, {at: 4.0, command: {linear: 0.0}}";
  const AssertionResult r = run(kEdge, events, 8.0);
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("came to rest at t=4."));
}

TEST_F(EdgeAssertions, CrossingAfterTheRestFails) {
  const std::string events = "{at: 3.0, command: {linear: 0.0}}, {at: 4.0, command: {linear: 0.3}}";
  const AssertionResult r = run(kEdge, events, 10.0);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("the robot's footprint crossed the edge"));
}

TEST_F(EdgeAssertions, ARobotThatNeverMovesFails) {
  const AssertionResult r = run(kEdge, "", 2.0, 0.0);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.message, HasSubstr("the robot never moved (nearest footprint corner 1.273 m from the edge)"));
}

// Progress: turning on the spot for a long time, fast, adds nothing; a turn
// while driving counts its arc.
TEST_F(EdgeAssertions, ProgressCountsTranslationOnly) {
  const AssertionResult spin = run("progress: {min_distance: 0.05}", "{at: 0.0, command: {angular: 3.0}}", 20.0, 0.0);
  EXPECT_FALSE(spin.passed) << spin.message;
  EXPECT_THAT(spin.message, HasSubstr("travelled only 0.0"));
  const AssertionResult arc = run("progress: {min_distance: 1.0, within: 5}", "{at: 0.0, command: {linear: 0.3, angular: 1.0}}", 5.0, 0.3);
  EXPECT_TRUE(arc.passed) << arc.message;  // 0.3 m/s on a 0.3 m circle: 1 m of path by about 3.5 s
}

}  // namespace
}  // namespace sim
