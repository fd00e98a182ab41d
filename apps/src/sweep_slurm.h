#pragma once
// The Slurm executor of `nodsim sweep` (docs/sweeps.md).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/sweep_plan.h"
#include "sweep_progress.h"

namespace apps {

// Runs `todo` (run indices) as Slurm job arrays: options.chunk runs per array
// task, each task `nodsim sweep SWEEP --out DIR --only-runs I,J,... -j 1` in
// this process's working directory, so a run is the same command as on the
// local executor. Waits with squeue (a setup without accounting storage has
// no sacct), taking each run.json as it appears; then submits the runs still
// missing (a cancelled task, a lost node) again, up to options.retries times.
// A job array still running from a killed sweep is waited for first.
// @throws std::runtime_error when sbatch refuses the job.
void run_on_slurm(const SweepPlan& plan, const std::vector<SweepRun>& runs, const SweepOptions& options,
                  const std::filesystem::path& out, const std::string& nodsim_executable, std::vector<std::size_t> todo,
                  std::vector<nlohmann::json>& records, Progress& progress);

}  // namespace apps
