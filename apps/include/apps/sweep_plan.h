#pragma once
// A sweep file and the runs it stands for: scenarios x parameter values x
// seeds (issue 14; format in docs/sweeps.md). Immutable once loaded.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace apps {

struct SweepParameter {
  std::string path;                 // a scenario field path, as `nodsim run --set` takes it
  std::vector<std::string> values;  // YAML text of each value, in order
  int line = 0;                     // of the parameter in the sweep file (1-based)
};

// Parameters drawn together: `count` points over their ranges, uniform or
// log-uniform, independently (random) or one per stratum of each
// (latin_hypercube), from the sweep's own seed: the set of runs is itself
// deterministic. Values are rounded to 6 significant digits.
struct SweepSamples {
  std::vector<std::string> paths;
  std::vector<std::pair<double, double>> ranges;  // [lo, hi] per path
  std::vector<std::vector<std::string>> rows;     // count rows of one value per path
  int line = 0;
};

// The Slurm executor's settings a sweep file may hold (flags win).
struct SweepSlurm {
  std::string partition, time_limit, memory;
  int chunk = 0;
};

struct SweepPlan {
  std::filesystem::path file;                   // the sweep file
  std::string name;
  std::vector<std::filesystem::path> scenarios; // resolved against the sweep file's folder
  std::vector<int> scenario_lines;
  std::vector<std::uint64_t> seeds;             // replace each scenario's seed and trials
  std::vector<SweepParameter> parameters;       // their product is swept ...
  std::optional<SweepSamples> samples;          // ... with each sample row
  SweepSlurm slurm;

  std::uint64_t content_hash = 0;               // FNV-1a of the file's bytes: a changed file is refused on resume
};

struct SweepRun {
  std::string id;                     // folder below DIR/runs: "<scenario stem>/p<combination>_s<seed>"
  std::size_t scenario = 0;           // index into SweepPlan::scenarios
  std::size_t combination = 0;        // index into the product of the parameters' values and the sample rows
  std::vector<std::string> overrides; // PATH=VALUE: one per parameter, then one per sampled path
  std::uint64_t seed = 0;
};

// @throws config::LoadError naming the sweep file, its line and the field,
// for a missing or malformed field, an empty list or grid, a grid with a
// non-positive step or more than max_runs points.
SweepPlan load_sweep(const std::filesystem::path& file, std::size_t max_runs);

// Every swept path: the parameters', then the samples'.
std::vector<std::string> swept_paths(const SweepPlan& plan);

// Every run in a fixed order (scenario, combination, seed).
// @throws config::LoadError when there are more than max_runs.
std::vector<SweepRun> expand_sweep(const SweepPlan& plan, std::size_t max_runs);

}  // namespace apps
