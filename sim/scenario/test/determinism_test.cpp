// Same scenario and seed => bit-identical state, step by step.
#include <gtest/gtest.h>

#include "sim/runner.h"
#include "sim/scenario.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

RunResult run(const std::string& scenario_file, drivers::TimeNs duration_ns = 0) {
  Scenario s = load_scenario(test::source_dir() / "scenarios" / scenario_file, PackageResolver());
  if (duration_ns > 0) s.duration_ns = duration_ns;
  RunOptions options;
  options.record_step_hashes = true;
  return run_scenario(s, options);
}

TEST(Determinism, DemoGivesTheSameHashAfterEveryStepOnTwoRuns) {
  const RunResult a = run("demo.yaml");
  const RunResult b = run("demo.yaml");
  ASSERT_EQ(a.step_hashes.size(), 12000u);
  ASSERT_EQ(a.step_hashes.size(), b.step_hashes.size());
  for (std::size_t i = 0; i < a.step_hashes.size(); ++i) {
    ASSERT_EQ(a.step_hashes[i], b.step_hashes[i]) << "runs diverge at step " << i;
  }
  EXPECT_EQ(a.final_hash, b.final_hash);
}

TEST(Determinism, DrawerEventAndContactsReplayBitForBit) {
  const RunResult a = run("drawers_opened_suddenly.yaml");
  const RunResult b = run("drawers_opened_suddenly.yaml");
  EXPECT_EQ(a.step_hashes, b.step_hashes);
  ASSERT_EQ(a.events.size(), 1u);
  EXPECT_EQ(a.events[0].stamp_ns, 2500 * drivers::kNsPerMillisecond);
}

TEST(Determinism, TheHashSeesAMicrometreOfDifference) {
  // A hash blind to small differences could not detect divergence.
  const RunResult a = run("demo.yaml", drivers::kNsPerSecond);
  Scenario s = load_scenario(test::source_dir() / "scenarios/demo.yaml", PackageResolver());
  s.duration_ns = drivers::kNsPerSecond;
  s.start.x_m += 1e-6;  // a micrometre elsewhere is another state
  EXPECT_NE(run_scenario(s).final_hash, a.final_hash);
}

}  // namespace
}  // namespace sim
