#include "apps/trial_stats.h"

#include <algorithm>
#include <cmath>

namespace apps {

// Not the whole run's length when there is no goal: a time that measures
// only the scenario's duration would make a mean of nothing (issue 13).
std::optional<double> execution_time_s(const sim::RunResult& r) {
  if (r.goal_time_ns < 0) return std::nullopt;
  return drivers::ns_to_seconds(r.goal_time_ns);
}

TrialStats trial_stats(std::size_t trials, std::size_t passed_trials, const std::vector<double>& passed_times_s) {
  TrialStats stats;
  stats.trials = trials;
  stats.success_rate = static_cast<double>(passed_trials) / static_cast<double>(trials);
  const double passed = static_cast<double>(passed_times_s.size());
  // Summed term by term as the first reports did: the published numbers
  // stay the same to the bit.
  double mean = 0, var = 0;
  for (double t : passed_times_s) mean += t / passed;
  for (double t : passed_times_s) var += (t - mean) * (t - mean) / std::max<double>(1.0, passed - 1.0);
  if (!passed_times_s.empty()) stats.mean_s = mean;
  if (passed_times_s.size() >= 2) stats.stddev_s = std::sqrt(var);
  return stats;
}

TrialStats trial_stats(const std::vector<RunRecord>& runs) {
  std::vector<double> times;
  std::size_t passed = 0;
  for (const auto& run : runs) {
    if (!run.result.passed) continue;
    ++passed;
    if (const auto t = execution_time_s(run.result)) times.push_back(*t);
  }
  return trial_stats(runs.size(), passed, times);
}

bool meets_min_success_rate(double success_rate, double min_success_rate) { return success_rate + 1e-12 >= min_success_rate; }

}  // namespace apps
