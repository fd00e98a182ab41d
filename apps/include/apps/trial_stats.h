#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "apps/run_record.h"

namespace apps {

// The second paper's Table 3 over a scenario's trials: how many reached
// their goal, and how long the successful ones took. A scenario without a
// goal assertion (reaches_goal, ends_at, ends_at_viewpoint) has no
// execution time: its mean and stddev stay empty.
struct TrialStats {
  std::size_t trials = 0;          // runs, one per seed
  double success_rate = 0.0;       // passed trials / trials
  std::optional<double> mean_s;    // mean execution time of the passed trials (s); none if no trial passed or there is no goal
  std::optional<double> stddev_s;  // their sample standard deviation, n - 1 (s); none below two passed trials
};

// A trial's execution time: until every goal first held (for ends_at and
// ends_at_viewpoint: the first arrival) (s); none when the scenario has no
// goal, or it never held.
std::optional<double> execution_time_s(const sim::RunResult& r);

// `passed_times_s`: the execution times of the passed trials that have one
// (all of them, or none when the scenario has no goal).
// @pre trials > 0 (a loaded scenario's trials have at least one seed), passed_trials <= trials.
TrialStats trial_stats(std::size_t trials, std::size_t passed_trials, const std::vector<double>& passed_times_s);
// Over the runs of a scenario's trials, in seed order.
TrialStats trial_stats(const std::vector<RunRecord>& runs);

// The rate is a ratio of small counts: 1e-12 absorbs its rounding, so 7/10
// meets a minimum of 0.7.
bool meets_min_success_rate(double success_rate, double min_success_rate);

}  // namespace apps
