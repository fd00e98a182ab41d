// never_enters with any region (axis-aligned box, oriented box, polygon) and
// never_crosses at any angle, on blind runs whose motion is known: the
// robot drives +x from the origin at 0.3 m/s (footprint: front 0.227 m,
// half width 0.19 m).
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

class RegionAssertions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("region_assertions");
    test::write_file(dir_, "w.yaml", "name: open\nfloor: {size: [12, 12]}\n");
  }
  Scenario load(const std::string& assertion, double duration = 5.0) {
    const auto path = test::write_file(dir_, "s.yaml",
                                       "name: regions\nworld: w.yaml\nrobot: package://pioneer3dx/robot.yaml\n"
                                       "sensors: {laser: {enabled: false}, stereo: {enabled: false}}\nseed: 1\nduration: " +
                                           std::to_string(duration) + "\ntask: {velocity: {linear: 0.3}}\nassertions:\n  - " + assertion + "\n");
    return load_scenario(path, test::repo_resolver());
  }
  AssertionResult run(const std::string& assertion, double duration = 5.0) {
    const RunResult r = run_scenario(load(assertion, duration));
    EXPECT_EQ(r.assertions.size(), 1u);
    return r.assertions.at(0);
  }
  std::string error(const std::string& assertion) {
    SCOPED_TRACE(assertion);
    return test::expect_load_error([&] { load(assertion); }).what();
  }
  std::filesystem::path dir_;
};

// A 2 x 2 cm post 10 cm left of the path: no footprint corner (at +-0.19 m)
// and not base_link ever enters it, the front edge sweeps over it. (The old
// judge looked at the corners and base_link only, and passed.)
TEST_F(RegionAssertions, NeverEntersCatchesARegionBetweenTwoCorners) {
  const AssertionResult r = run("never_enters: {min: [1.0, 0.1], max: [1.02, 0.12]}");
  EXPECT_FALSE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("the robot entered [1.000, 1.020] x [0.100, 0.120]"));
  // When the front edge reaches x = 1.0: about (1.0 - 0.227) / 0.3 = 2.6 s, plus the start's ramp.
  EXPECT_GT(r.at_ns, 2 * drivers::kNsPerSecond);
  EXPECT_LT(r.at_ns, 3 * drivers::kNsPerSecond);
}

TEST_F(RegionAssertions, NeverEntersAnOrientedBoxAcrossThePath) {
  const AssertionResult r = run("never_enters: {center: [1.2, 0.0], size: [0.6, 0.02], yaw_deg: 45}");
  EXPECT_FALSE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("the robot entered the 0.600 x 0.020 m box at (1.200, 0.000), yaw 45.0 deg"));
}

TEST_F(RegionAssertions, NeverEntersAnOrientedBoxBesideThePathHolds) {
  // Turned 30 degrees, its nearest corner about 0.1 m from the robot's side.
  const AssertionResult r = run("never_enters: {center: [1.0, 0.55], size: [0.4, 0.2], yaw_deg: 30}");
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("never entered the 0.400 x 0.200 m box"));
}

// A U-shaped region around the path, open toward the robot: the robot drives
// into the notch without entering the polygon until it reaches the bottom.
TEST_F(RegionAssertions, NeverEntersANonConvexPolygonThroughItsNotch) {
  const std::string u = "never_enters: {polygon: [[1.0, 0.3], [2.0, 0.3], [2.0, -0.3], [1.0, -0.3], [1.0, -0.25], [1.6, -0.25], "
                        "[1.6, 0.25], [1.0, 0.25]]}";
  const AssertionResult r = run(u, 8.0);
  EXPECT_FALSE(r.passed) << r.message;
  EXPECT_THAT(r.message, HasSubstr("the robot entered the polygon (1.000, 0.300)-(2.000, 0.300)"));
  // The front reaches the notch's bottom (x = 1.6) after about 4.6 s, not its mouth (x = 1.0) after 2.6 s.
  EXPECT_GT(r.at_ns, 4 * drivers::kNsPerSecond);
  EXPECT_LT(r.at_ns, 5 * drivers::kNsPerSecond);
}

TEST_F(RegionAssertions, NeverEntersRefusesBadRegions) {
  EXPECT_THAT(error("never_enters: {polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}"),
              HasSubstr("field 'assertions[0].never_enters.polygon': expected a simple polygon (edges 0 and 2 cross or touch)"));
  EXPECT_THAT(error("never_enters: {polygon: [[2, 0], [3, 0]]}"), HasSubstr("expected at least 3 points"));
  EXPECT_THAT(error("never_enters: {polygon: [2, 0]}"), HasSubstr("never_enters.polygon[0]"));
  EXPECT_THAT(error("never_enters: {center: [2, 0], size: [1, 0], yaw_deg: 10}"), HasSubstr("never_enters.size"));
  EXPECT_THAT(error("never_enters: {center: [2, 0], size: [1, 1], min: [0, 0]}"), HasSubstr("never_enters.min': unknown field"));
  EXPECT_THAT(error("never_enters: {max: [2, 0]}"), HasSubstr("a region: {min: [x, y], max: [x, y]}, {center: [x, y]"));
  EXPECT_THAT(error("never_enters: [1, 2]"), HasSubstr("a region"));
}

// A segment at 15, 45 and 60 degrees to the heading whose end pokes 2 cm
// into the path ahead: the front edge reaches the end between the corners.
TEST_F(RegionAssertions, NeverCrossesCatchesASegmentEndAtAnyAngle) {
  for (const int deg : {15, 45, 60}) {
    SCOPED_TRACE(deg);
    const double a = deg * 3.14159265358979 / 180.0;
    const std::string to = "[" + std::to_string(1.0 + 2.0 * std::cos(a)) + ", " + std::to_string(0.17 + 2.0 * std::sin(a)) + "]";
    const AssertionResult r = run("never_crosses: {from: [1.0, 0.17], to: " + to + "}");
    EXPECT_FALSE(r.passed) << r.message;
    EXPECT_THAT(r.message, HasSubstr("footprint reached the segment (1.000, 0.170)"));
    // The front edge at x = 1.0: about 2.6 s.
    EXPECT_LT(r.at_ns, 3 * drivers::kNsPerSecond);
  }
}

// A whole line at 15, 45 and 60 degrees across the path, and the same line
// moved beyond where the run ends.
TEST_F(RegionAssertions, NeverCrossesALineAcrossThePathAtAnyAngle) {
  for (const int deg : {15, 45, 60}) {
    SCOPED_TRACE(deg);
    const double a = deg * 3.14159265358979 / 180.0;
    const auto line = [&](double x0) {
      return "never_crosses: {from: [" + std::to_string(x0 - 3.0 * std::cos(a)) + ", " + std::to_string(-3.0 * std::sin(a)) + "], to: [" +
             std::to_string(x0 + 3.0 * std::cos(a)) + ", " + std::to_string(3.0 * std::sin(a)) + "]}";
    };
    EXPECT_FALSE(run(line(1.5), 6.0).passed);
    const AssertionResult far = run(line(3.5), 6.0);  // the front reaches about x = 1.95 by 6 s
    EXPECT_TRUE(far.passed) << far.message;
  }
}

}  // namespace
}  // namespace sim
