// The reactive stack's state reaches assertions through its StackProbe
// adapter (apps/src/stack_attachment.cpp): stack_status works for it.
#include "apps/stack_attachment.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/runner.h"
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

TEST(ReactiveProbe, ADeadEndEndsInTheStatusBlocked) {
  const sim::Scenario s = dead_end("  - no_contact: {}\n  - stack_status: {is: blocked, by: 20}\n", 20.0);
  AttachedStack holder;
  const sim::RunResult r = run(s, &holder);
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_EQ(holder.probe->status(), "blocked");
}

}  // namespace
}  // namespace apps
