#include "apps/trial_stats.h"

#include <algorithm>
#include <cmath>

namespace apps {

double execution_time_s(const sim::RunResult& r) {
  return drivers::ns_to_seconds(r.goal_time_ns >= 0 ? r.goal_time_ns : r.sim_time_ns);
}

TrialStats trial_stats(std::size_t trials, const std::vector<double>& passed_times_s) {
  TrialStats stats;
  stats.trials = trials;
  const double passed = static_cast<double>(passed_times_s.size());
  stats.success_rate = passed / static_cast<double>(trials);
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
  for (const auto& run : runs) {
    if (run.result.passed) times.push_back(execution_time_s(run.result));
  }
  return trial_stats(runs.size(), times);
}

bool meets_min_success_rate(double success_rate, double min_success_rate) { return success_rate + 1e-12 >= min_success_rate; }

}  // namespace apps
