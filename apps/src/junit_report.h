#pragma once
#include <string>
#include <vector>

#include "sim/runner.h"
#include "sim/scenario.h"

namespace apps {

// One run of a scenario as the reports see it.
struct RunRecord {
  sim::RunResult result;
  double wall_s = 0.0;  // wall-clock time of the run (s)
};

// JUnit XML for CI dashboards: one <testsuite> per scenario, one <testcase>
// per assertion (and per trial when the scenario has trials), with the
// failure message naming the sim time, place and snapshot.
std::string junit_xml(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, bool passed);

}  // namespace apps
