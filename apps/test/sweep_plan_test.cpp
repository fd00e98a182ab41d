// Sweep files into runs: grids by index (no summed rounding), the product's
// order, the limits.
#include "apps/sweep_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "config/load_error.h"

namespace apps {
namespace {

namespace fs = std::filesystem;

fs::path write_sweep(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "nodsim_sweep_plan_test";
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "name: a\n";  // stands for a scenario: the plan only checks it exists
  std::ofstream(dir / "b.yaml") << "name: b\n";
  std::ofstream(dir / name) << body;
  return dir / name;
}

TEST(SweepPlan, AGridsPointsAreWrittenAsAUserWouldWriteThem) {
  const SweepPlan p = load_sweep(write_sweep("grid.yaml", "scenarios: [a.yaml]\nseeds: [1]\nparameters:\n"
                                                          "  - {path: x, grid: {start: 0.1, stop: 0.7, step: 0.1}}\n"),
                                 100);
  EXPECT_EQ(p.parameters.at(0).values, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"}));
}

TEST(SweepPlan, RunsAreScenarioThenCombinationThenSeedTheLastParameterFastest) {
  const SweepPlan p = load_sweep(write_sweep("product.yaml", "scenarios: [a.yaml, b.yaml]\nseeds: [7, 8]\nparameters:\n"
                                                             "  - {path: u, values: [1, 2]}\n  - {path: v, values: [x, y, z]}\n"),
                                 100);
  const std::vector<SweepRun> runs = expand_sweep(p, 100);
  ASSERT_EQ(runs.size(), 2u * 6u * 2u);
  EXPECT_EQ(runs[0].id, "a/p0000_s7");
  EXPECT_EQ(runs[1].id, "a/p0000_s8");
  EXPECT_EQ(runs[2].overrides, (std::vector<std::string>{"u=1", "v=y"}));
  EXPECT_EQ(runs[6].overrides, (std::vector<std::string>{"u=2", "v=x"}));
  EXPECT_EQ(runs[12].id, "b/p0000_s7");
  EXPECT_THROW(expand_sweep(p, 23), config::LoadError);
}

TEST(SweepPlan, ExactlyOneOfValuesOrGridAndNoEmptyList) {
  EXPECT_THROW(load_sweep(write_sweep("both.yaml", "scenarios: [a.yaml]\nseeds: [1]\nparameters:\n"
                                                   "  - {path: x, values: [1], grid: {start: 0, stop: 1, step: 1}}\n"),
                          100),
               config::LoadError);
  EXPECT_THROW(load_sweep(write_sweep("empty.yaml", "scenarios: [a.yaml]\nseeds: [1]\nparameters:\n  - {path: x, values: []}\n"), 100),
               config::LoadError);
  EXPECT_THROW(load_sweep(write_sweep("noseeds.yaml", "scenarios: [a.yaml]\nseeds: []\n"), 100), config::LoadError);
  EXPECT_THROW(load_sweep(write_sweep("missing.yaml", "scenarios: [nowhere.yaml]\nseeds: [1]\n"), 100), config::LoadError);
}

TEST(SweepPlan, ALatinHypercubeHasOnePointPerStratumOfEachRangeAndTheSameOnesForTheSameSeed) {
  const std::string body = "scenarios: [a.yaml]\nseeds: [1]\nsamples:\n  count: 10\n  seed: 42\n  parameters:\n"
                           "    - {path: u, range: [0, 1]}\n    - {path: v, range: [0.01, 100], log: true}\n";
  const SweepPlan p = load_sweep(write_sweep("lhs.yaml", body), 100);
  ASSERT_TRUE(p.samples);
  ASSERT_EQ(p.samples->rows.size(), 10u);
  std::vector<int> u_strata(10, 0), v_strata(10, 0);
  for (const auto& row : p.samples->rows) {
    ++u_strata.at(static_cast<std::size_t>(std::stod(row[0]) * 10));
    ++v_strata.at(static_cast<std::size_t>((std::log10(std::stod(row[1])) + 2.0) / 4.0 * 10));
  }
  EXPECT_EQ(u_strata, std::vector<int>(10, 1));
  EXPECT_EQ(v_strata, std::vector<int>(10, 1));
  EXPECT_EQ(load_sweep(write_sweep("lhs2.yaml", body), 100).samples->rows, p.samples->rows);
  const SweepPlan other = load_sweep(write_sweep("lhs3.yaml", body.substr(0, body.find("seed: 42")) + "seed: 43" +
                                                                body.substr(body.find("seed: 42") + 8)),
                                     100);
  EXPECT_NE(other.samples->rows, p.samples->rows);
  const std::vector<SweepRun> runs = expand_sweep(p, 100);
  ASSERT_EQ(runs.size(), 10u);
  EXPECT_EQ(runs[3].overrides, (std::vector<std::string>{"u=" + p.samples->rows[3][0], "v=" + p.samples->rows[3][1]}));
}

TEST(SweepPlan, TheSlurmSettingsOfTheFile) {
  const SweepPlan p = load_sweep(write_sweep("slurm.yaml", "scenarios: [a.yaml]\nseeds: [1]\n"
                                                           "slurm: {partition: batch, time: '00:10:00', mem: 2G, chunk: 4}\n"),
                                 100);
  EXPECT_EQ(p.slurm.partition, "batch");
  EXPECT_EQ(p.slurm.time_limit, "00:10:00");
  EXPECT_EQ(p.slurm.memory, "2G");
  EXPECT_EQ(p.slurm.chunk, 4);
  EXPECT_THROW(load_sweep(write_sweep("slurm_bad.yaml", "scenarios: [a.yaml]\nseeds: [1]\nslurm: {queue: x}\n"), 100), config::LoadError);
}

TEST(SweepPlan, ALogRangeMustLieAboveZero) {
  EXPECT_THROW(load_sweep(write_sweep("log0.yaml", "scenarios: [a.yaml]\nseeds: [1]\nsamples: {count: 3, seed: 1, parameters: "
                                                   "[{path: v, range: [0, 1], log: true}]}\n"),
                          100),
               config::LoadError);
}

}  // namespace
}  // namespace apps
