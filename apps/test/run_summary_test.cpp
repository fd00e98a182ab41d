// summary.json's fields on hand-made runs.
#include "apps/run_summary.h"

#include <gtest/gtest.h>

#include "sim/state_hasher.h"

namespace apps {
namespace {

RunRecord one_run() {
  RunRecord r;
  r.wall_s = 2.0;
  r.result.seed = 7;
  r.result.sim_time_ns = drivers::seconds_to_ns(10.0);
  r.result.steps = 10000;
  r.result.final_hash = 0x1234;
  r.result.sensor_hash = 0xabcd;
  r.result.laser_scans = 130;
  r.result.stereo_frames = 0;
  r.result.touched = {"floor", "can_1"};
  r.result.snapshots.push_back({drivers::seconds_to_ns(1.5), "chase", "chase.png"});
  sim::AssertionResult held{"no_contact", 12, true, "held", -1, "", {}};
  sim::AssertionResult failed{"reaches_goal", 14, false, "not reached", drivers::seconds_to_ns(9.0), "failure.png", {}};
  r.result.assertions = {held, failed};
  r.result.passed = false;
  r.result.failures = {"reaches_goal (s.yaml:14): not reached"};
  return r;
}

TEST(RunJson, HoldsEveryField) {
  const nlohmann::json j = run_json(one_run(), 3);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["failures"], nlohmann::json({"reaches_goal (s.yaml:14): not reached"}));
  EXPECT_EQ(j["state_hash"], sim::hash_hex(0x1234));
  EXPECT_EQ(j["sensor_hash"], sim::hash_hex(0xabcd));
  EXPECT_EQ(j["steps"], 10000);
  EXPECT_EQ(j["laser_scans"], 130);
  EXPECT_EQ(j["stereo_frames"], 0);
  EXPECT_EQ(j["threads"], 3);
  EXPECT_EQ(j["touched"], nlohmann::json({"floor", "can_1"}));
  EXPECT_TRUE(j["goal_time_s"].is_null());
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["wall_time_s"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 5.0);
  ASSERT_EQ(j["snapshots"].size(), 1u);
  EXPECT_EQ(j["snapshots"][0], nlohmann::json({{"name", "chase"}, {"t_s", 1.5}, {"file", "chase.png"}}));
}

TEST(RunJson, AssertionsCarryTheirTimeAndSnapshotOnlyWhenTheyHaveOne) {
  const nlohmann::json a = run_json(one_run(), 2)["assertions"];
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], nlohmann::json({{"kind", "no_contact"}, {"line", 12}, {"passed", true}, {"message", "held"}, {"t_s", nullptr}}));
  EXPECT_EQ(a[1]["t_s"], 9.0);
  EXPECT_EQ(a[1]["snapshot"], "failure.png");
}

TEST(RunJson, NoWallTimeGivesARealTimeFactorOfZero) {
  RunRecord r = one_run();
  r.wall_s = 0.0;
  r.result.goal_time_ns = drivers::seconds_to_ns(4.0);
  const nlohmann::json j = run_json(r, 2);
  EXPECT_EQ(j["real_time_factor"], 0.0);
  EXPECT_EQ(j["goal_time_s"], 4.0);
}

sim::Scenario scenario(bool trials) {
  sim::Scenario s;
  s.name = "demo";
  s.family = "paper";
  s.source = "scenarios/demo.yaml";
  if (trials) s.trials = sim::Trials{{1, 2, 3}, 0.6};
  return s;
}

TEST(SummaryJson, OneRunIsItsRunJsonWithTheScenario) {
  const nlohmann::json j = summary_json(scenario(false), {one_run()}, 2);
  nlohmann::json expected = run_json(one_run(), 2);
  expected["scenario"] = "demo";
  expected["family"] = "paper";
  expected["source"] = "scenarios/demo.yaml";
  EXPECT_EQ(j, expected);
}

std::vector<RunRecord> three_trials() {
  std::vector<RunRecord> runs(3, one_run());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    sim::RunResult& r = runs[i].result;
    r.seed = i + 1;
    r.final_hash = 100 + i;
    r.passed = i != 1;
    r.failures = r.passed ? std::vector<std::string>{} : std::vector<std::string>{"no_contact (demo.yaml:3): touched"};
    r.goal_time_ns = drivers::seconds_to_ns(i == 0 ? 4.0 : 6.0);
  }
  return runs;
}

TEST(SummaryJson, TrialsHaveTable3AndAHashOverEveryTrial) {
  const nlohmann::json j = summary_json(scenario(true), three_trials(), 2);
  ASSERT_EQ(j["trials"].size(), 3u);
  EXPECT_EQ(j["trials"][1]["seed"], 2);
  const nlohmann::json& t = j["table3"];
  EXPECT_EQ(t["trials"], 3);
  EXPECT_DOUBLE_EQ(t["success_rate"].get<double>(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(t["execution_time_mean_s"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(t["execution_time_stddev_s"].get<double>(), std::sqrt(2.0));
  EXPECT_EQ(t["min_success_rate"], 0.6);
  EXPECT_EQ(j["passed"], true);
  EXPECT_EQ(j["failures"], nlohmann::json({"seed 2: no_contact (demo.yaml:3): touched"}));
  sim::StateHasher all;
  for (std::uint64_t h = 100; h < 103; ++h) all.add(h);
  EXPECT_EQ(j["state_hash"], sim::hash_hex(all.value()));
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(j["wall_time_s"].get<double>(), 6.0);
  EXPECT_EQ(j["scenario"], "demo");
}

TEST(SummaryJson, TrialsBelowTheMinimumRateFailAndSaySo) {
  std::vector<RunRecord> runs = three_trials();
  runs[2].result.passed = false;
  const nlohmann::json j = summary_json(scenario(true), runs, 2);
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["failures"][0], "success rate 0.333333 below min_success_rate 0.600000");
  EXPECT_TRUE(j["table3"]["execution_time_stddev_s"].is_null());
  EXPECT_EQ(j["table3"]["execution_time_mean_s"], 4.0);
}

}  // namespace
}  // namespace apps
