// The second paper's Table 3 statistics on inputs with known answers.
#include "apps/trial_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace apps {
namespace {

// Ten trials: eight reach the goal after 10, 12, ..., 24 s, two fail.
std::vector<RunRecord> ten_trials() {
  std::vector<RunRecord> runs(10);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    sim::RunResult& r = runs[i].result;
    r.seed = i + 1;
    r.sim_time_ns = drivers::seconds_to_ns(60.0);
    if (i < 8) {
      r.goal_time_ns = drivers::seconds_to_ns(10.0 + 2.0 * static_cast<double>(i));
    } else {
      r.passed = false;
    }
  }
  return runs;
}

TEST(TrialStats, TenTrialsWithKnownTimes) {
  const TrialStats s = trial_stats(ten_trials());
  EXPECT_EQ(s.trials, 10u);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.8);
  ASSERT_TRUE(s.mean_s.has_value());
  EXPECT_DOUBLE_EQ(*s.mean_s, 17.0);
  // Squared deviations 49+25+9+1+1+9+25+49 = 168 over n - 1 = 7.
  ASSERT_TRUE(s.stddev_s.has_value());
  EXPECT_DOUBLE_EQ(*s.stddev_s, std::sqrt(24.0));
}

TEST(TrialStats, OnlyPassedTrialsCountTowardTheTimes) {
  std::vector<RunRecord> runs = ten_trials();
  runs[9].result.goal_time_ns = drivers::seconds_to_ns(1000.0);  // reached late, but failed another check
  const TrialStats s = trial_stats(runs);
  EXPECT_DOUBLE_EQ(*s.mean_s, 17.0);
}

TEST(TrialStats, ATrialTakesUntilItsGoalsHeldAndWithoutAGoalHasNoTime) {
  sim::RunResult r;
  r.sim_time_ns = drivers::seconds_to_ns(12.5);
  EXPECT_FALSE(execution_time_s(r).has_value());  // not the run's 12.5 s
  r.goal_time_ns = drivers::seconds_to_ns(3.25);
  ASSERT_TRUE(execution_time_s(r).has_value());
  EXPECT_DOUBLE_EQ(*execution_time_s(r), 3.25);
}

TEST(TrialStats, TrialsWithoutAGoalReportNoTimeNotAMeanOverNothing) {
  std::vector<RunRecord> runs(4);
  for (auto& run : runs) run.result.sim_time_ns = drivers::seconds_to_ns(30.0);  // every one passed, none has a goal
  const TrialStats s = trial_stats(runs);
  EXPECT_DOUBLE_EQ(s.success_rate, 1.0);
  EXPECT_FALSE(s.mean_s.has_value());
  EXPECT_FALSE(s.stddev_s.has_value());
}

TEST(TrialStats, OnePassedTrialHasAMeanButNoStddev) {
  const TrialStats s = trial_stats(4, 1, {7.5});
  EXPECT_DOUBLE_EQ(s.success_rate, 0.25);
  EXPECT_DOUBLE_EQ(*s.mean_s, 7.5);
  EXPECT_FALSE(s.stddev_s.has_value());
}

TEST(TrialStats, NoPassedTrialHasNeitherMeanNorStddev) {
  const TrialStats s = trial_stats(3, 0, {});
  EXPECT_EQ(s.success_rate, 0.0);
  EXPECT_FALSE(s.mean_s.has_value());
  EXPECT_FALSE(s.stddev_s.has_value());
}

TEST(TrialStats, MinSuccessRateToleratesOnlyRounding) {
  EXPECT_TRUE(meets_min_success_rate(7.0 / 10.0, 0.7));
  EXPECT_TRUE(meets_min_success_rate(1.0, 1.0));
  EXPECT_FALSE(meets_min_success_rate(0.6, 0.7));
  EXPECT_FALSE(meets_min_success_rate(0.7 - 1e-9, 0.7));
}

}  // namespace
}  // namespace apps
