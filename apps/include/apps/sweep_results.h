#pragma once
// What a sweep keeps of each run (run.json) and of all of them
// (results.csv, results.json), all written through a rename: a sweep
// killed at any moment leaves every completed run's record whole.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/sweep_plan.h"

namespace apps {

// What a run is: id, scenario, seed, overrides (PATH: VALUE text).
nlohmann::json run_inputs(const SweepPlan& plan, const SweepRun& run);

// The record of one finished run (run_inputs and what came of it), from its exit and its folder's summary.json.
// outcome: "passed" (exit 0), "failed" (exit 1: an assertion, a result),
// "error" (bad input, a crash or exit 3).
nlohmann::json run_record(const SweepPlan& plan, const SweepRun& run, int exit_code, int signal, int attempts,
                          double wall_s, const std::filesystem::path& run_dir);

// One row per record, in the runs' order; parameter columns by path.
std::string results_csv(const SweepPlan& plan, const std::vector<nlohmann::json>& records);
nlohmann::json results_json(const SweepPlan& plan, const std::vector<nlohmann::json>& records);

// results.csv and results.json in `out` from the records that are not null.
void write_sweep_results(const SweepPlan& plan, const std::filesystem::path& out, const std::vector<nlohmann::json>& records);

// Each run's run.json below out/runs, by run index; null where the run is
// still to do: no record, an unreadable one, an error (not a result: a
// resumed sweep tries again) or one of other inputs (a --force'd, changed
// sweep's).
// Of `runs` (indices), those whose record is still null, in order.
std::vector<std::size_t> still_to_do(const std::vector<std::size_t>& runs, const std::vector<nlohmann::json>& records);

nlohmann::json load_run_record(const SweepPlan& plan, const SweepRun& run, const std::filesystem::path& out);
std::vector<nlohmann::json> load_run_records(const SweepPlan& plan, const std::vector<SweepRun>& runs,
                                             const std::filesystem::path& out);

}  // namespace apps
