// Sweep files into runs: grids by index (no summed rounding), the product's
// order, the limits.
#include "apps/sweep_plan.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace apps
