#pragma once
#include <string>
#include <vector>

#include "apps/run_record.h"
#include "sim/scenario.h"

namespace apps {

// JUnit XML for CI dashboards: one <testsuite> per scenario, one <testcase>
// per assertion (and per trial when the scenario has trials), with the
// failure message naming the sim time, place and snapshot.
std::string junit_xml(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, bool passed);

}  // namespace apps
