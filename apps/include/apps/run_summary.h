#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "apps/run_record.h"
#include "apps/trial_stats.h"
#include "sim/scenario.h"

namespace apps {

// summary.json, the machine-readable outcome of `nodsim run`. Wall-clock
// fields (wall_time_s, real_time_factor) are the only ones that vary
// between identical runs.

// One assertion's verdict: kind, line, passed, message, t_s (null: decided
// at the end), snapshot (only when one was taken).
nlohmann::json assertion_json(const sim::AssertionResult& a);

// One run: verdict, failures, assertions, snapshots, hashes, sensor counts,
// touched bodies, goal and sim times. `threads` is the ray-casting thread
// count, recorded to show the outputs do not depend on it.
nlohmann::json run_json(const RunRecord& r, int threads);

// The Table 3 block: trials, success_rate, execution time mean and stddev
// (null when undefined) and the scenario's min_success_rate.
nlohmann::json table3_json(const TrialStats& stats, double min_success_rate);

// The whole summary of a scenario's runs: run_json of its one run, or for
// trials every run under "trials", Table 3, and a state_hash over every
// trial's final hash in seed order. Always has "passed" and "failures",
// and the scenario's name, family and source file.
// @pre runs holds one run, or one per seed of scenario.trials.
nlohmann::json summary_json(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, int threads);

}  // namespace apps
