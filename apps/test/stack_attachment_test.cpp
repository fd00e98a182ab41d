// The stacks' state reaches assertions through their StackProbe adapters
// (apps/src/stack_attachment.cpp): stack_status works for both, the
// viewpoint stack reports its target, and a stack on a robot without the
// sensors it reads is refused as bad configuration (exit 2), naming the field.
#include "apps/stack_attachment.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <gmock/gmock.h>

#include "config/load_error.h"
#include "sim/runner.h"
#include "testing/load_errors.h"
#include "testing/test_paths.h"

namespace apps {
namespace {

// A dead-end corridor too narrow to turn in (walls 0.28 m from base_link,
// the footprint's corners sweep 0.30 m) and a reactive robot told to go
// straight into it.
sim::Scenario dead_end(const std::string& assertions, double duration_s) {
  const auto dir = sim::test::scratch_dir("stack_attachment");
  sim::test::write_file(dir, "dead_end_world.yaml", R"(name: dead_end
materials:
  paint: {rgba: [0.9, 0.9, 0.9, 1], reflectivity: 0.8, friction: 0.5}
floor: {size: [8, 6], center: [0.5, 0], material: default}
walls:
  - {name: wall_left, from: [-0.5, 0.33], to: [2.0, 0.33], height: 0.8, thickness: 0.1, material: paint}
  - {name: wall_right, from: [-0.5, -0.33], to: [2.0, -0.33], height: 0.8, thickness: 0.1, material: paint}
  - {name: wall_end, from: [2.05, -0.38], to: [2.05, 0.38], height: 0.8, thickness: 0.1, material: paint}
)");
  const auto file = sim::test::write_file(dir, "dead_end.yaml", "name: dead_end\nfamily: cans\nworld: dead_end_world.yaml\n"
                                          "robot: package://pioneer3dx/robot.yaml\npackage_path: [" +
                                              (sim::test::source_dir() / "robots").string() + "]\nseed: 3\nduration: " +
                                              std::to_string(duration_s) +
                                              "\nstart: {x: 0.3, y: 0.0, yaw: 0.0}\n"
                                              "task: {velocity: {linear: 0.3, angular: 0.0}}\n"
                                              "sensors: {stereo: {enabled: false}}\n"
                                              "stack: {reactive: {perception: 3d}}\nassertions:\n" +
                                              assertions);
  return sim::load_scenario(file, sim::test::repo_resolver());
}

sim::RunResult run(const sim::Scenario& scenario, AttachedStack* holder) {
  sim::RunOptions options;
  options.threads = 2;
  options.attach_stack = attach_stack(scenario, holder);
  return sim::run_scenario(scenario, options);
}

TEST(ReactiveProbe, ReportsTheBehavioursStateAsAStatusWord) {
  const sim::Scenario s = dead_end("  - stack_status: {is: driving, by: 0.5}\n", 0.5);
  AttachedStack holder;
  const sim::RunResult r = run(s, &holder);
  ASSERT_TRUE(holder.probe);
  EXPECT_TRUE(holder.probe->reports_status());
  EXPECT_EQ(holder.probe->status(), "driving");
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front());
}

TEST(ReactiveProbe, KnowsItsStatusWords) {
  const sim::Scenario s = dead_end("  - stack_status: {is: unreachable}\n", 0.1);
  AttachedStack holder;
  const sim::RunResult r = run(s, &holder);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_THAT(r.failures[0], ::testing::HasSubstr("'unreachable' is no status this stack reports (it reports 'driving', 'turning', "
                                                  "'backing_off', 'blocked')"));
}

TEST(ReactiveProbe, ADeadEndEndsInTheStatusBlocked) {
  const sim::Scenario s = dead_end("  - no_contact: {}\n  - stack_status: {is: blocked, by: 20}\n", 20.0);
  AttachedStack holder;
  const sim::RunResult r = run(s, &holder);
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_EQ(holder.probe->status(), "blocked");
}

// The second paper's Figure 5 box, and the viewpoint stack looking for it.
sim::Scenario figure5_viewpoint(const std::string& sensors, const std::string& assertions, double duration_s,
                                const std::vector<sim::ScenarioOverride>& overrides = {}) {
  const auto dir = sim::test::scratch_dir("stack_attachment_viewpoint");
  const auto file = sim::test::write_file(dir, "figure5.yaml", "name: figure5\nfamily: viewpoint\nworld: package://nodsim_worlds/figure5_box.yaml\n"
                                          "robot: package://pioneer3dx/robot.yaml\npackage_path: [" +
                                              (sim::test::source_dir() / "robots").string() + ", " + (sim::test::source_dir() / "worlds").string() +
                                              "]\nseed: 1\nduration: " + std::to_string(duration_s) +
                                              "\ntask: {viewpoint: {}}\n" + sensors + "stack: {viewpoint: {}}\nassertions:\n" + assertions);
  return sim::load_scenario(file, sim::test::repo_resolver(), overrides);
}

TEST(ViewpointProbe, ReportsItsStatusWordAndATarget) {
  // Three detections (0.4 s at 5 Hz) confirm the box; then it drives.
  const sim::Scenario s = figure5_viewpoint("", "  - stack_status: {is: driving, by: 1.0}\n", 1.0);
  AttachedStack holder;
  const sim::RunResult r = run(s, &holder);
  ASSERT_TRUE(holder.probe);
  EXPECT_TRUE(holder.probe->reports_status());
  EXPECT_TRUE(holder.probe->reports_target());
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front());
  // What it reports is the stack's own committed target, in odom.
  ASSERT_TRUE(holder.viewpoint->target().has_value());
  EXPECT_EQ(holder.probe->committed_target().has_value(), holder.viewpoint->target().has_value());
  EXPECT_EQ(holder.probe->target_selected_at().has_value(), holder.viewpoint->target().has_value());
}

TEST(ViewpointProbe, KnowsItsStatusWordsAndRefusesOthersAtOnce) {
  AttachedStack holder;
  const sim::RunResult typo = run(figure5_viewpoint("", "  - stack_status: {is: nothing found, by: 0.2}\n", 0.2), &holder);
  ASSERT_EQ(typo.failures.size(), 1u);
  EXPECT_THAT(typo.failures[0], ::testing::HasSubstr("'nothing found' is no status this stack reports (it reports 'searching', 'driving', "
                                                     "'reached', 'unreachable', 'nothing_found')"));
  EXPECT_EQ(typo.assertions.at(0).at_ns, 0);
  // A word it has, but does not report in this run, fails at the deadline.
  const sim::RunResult later = run(figure5_viewpoint("", "  - stack_status: {is: nothing_found, by: 1.0}\n", 1.0), &holder);
  ASSERT_EQ(later.failures.size(), 1u);
  EXPECT_THAT(later.failures[0], ::testing::HasSubstr("never reported 'nothing_found' by the deadline (it reported 'searching', 'driving')"));
}

TEST(StackAttachment, TheViewpointStackOnARobotWithoutItsLaserIsBadConfiguration) {
  const sim::Scenario s = figure5_viewpoint("sensors: {laser: {enabled: false}}\n", "  - no_contact: {}\n", 0.2);
  AttachedStack holder;
  const config::LoadError e = sim::test::expect_load_error([&] { attach_stack(s, &holder); });
  EXPECT_THAT(e.what(), ::testing::HasSubstr("figure5.yaml:"));
  EXPECT_THAT(e.what(), ::testing::HasSubstr("field 'stack.viewpoint': expected a robot with its laser"));
  EXPECT_THAT(e.what(), ::testing::HasSubstr("disables it (sensors.laser.enabled: false)"));
}

TEST(StackAttachment, TheViewpointStackWithoutTheStereoPairIsBadConfiguration) {
  const sim::Scenario s = figure5_viewpoint("sensors: {stereo: {enabled: false}}\n", "  - no_contact: {}\n", 0.2);
  AttachedStack holder;
  const config::LoadError e = sim::test::expect_load_error([&] { attach_stack(s, &holder); });
  EXPECT_THAT(e.what(), ::testing::HasSubstr("expected a robot with its stereo pair"));
  EXPECT_THAT(e.what(), ::testing::HasSubstr("(sensors.stereo.enabled: false)"));
}

TEST(StackAttachment, TheReactiveStackWithoutItsLaserIsBadConfiguration) {
  const sim::Scenario s = dead_end("  - no_contact: {}\n", 0.2);
  sim::Scenario blind = s;
  blind.sensors.laser_enabled = false;
  AttachedStack holder;
  const config::LoadError e = sim::test::expect_load_error([&] { attach_stack(blind, &holder); });
  EXPECT_THAT(e.what(), ::testing::HasSubstr("field 'stack.reactive': expected a robot with its laser"));
}

// A stack parameter set with --set is checked when the stack is attached,
// and the error names the flag; an error about the stack section itself
// (a sensor the robot lacks) still names the file.
TEST(StackAttachment, AStackParameterSetOnTheCommandLineIsCheckedAndItsErrorNamesTheFlag) {
  const sim::Scenario s = figure5_viewpoint("", "  - no_contact: {}\n", 0.2, {{"stack.viewpoint.tracker.trim_fraction", "0.9", ""}});
  AttachedStack holder;
  const config::LoadError e = sim::test::expect_load_error([&] { attach_stack(s, &holder); });
  EXPECT_THAT(e.what(), ::testing::HasSubstr("--set stack.viewpoint.tracker.trim_fraction=0.9: field 'stack.viewpoint.tracker.trim_fraction'"));

  const sim::Scenario blind =
      figure5_viewpoint("sensors: {laser: {enabled: false}}\n", "  - no_contact: {}\n", 0.2, {{"stack.viewpoint.tracker.trim_fraction", "0.2", ""}});
  const config::LoadError f = sim::test::expect_load_error([&] { attach_stack(blind, &holder); });
  EXPECT_THAT(f.what(), ::testing::HasSubstr("figure5.yaml:"));
  EXPECT_THAT(f.what(), ::testing::HasSubstr("expected a robot with its laser"));
}

}  // namespace
}  // namespace apps
