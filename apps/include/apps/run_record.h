#pragma once
#include "sim/runner.h"

namespace apps {

// One run of a scenario as the reports see it.
struct RunRecord {
  sim::RunResult result;
  double wall_s = 0.0;  // wall-clock time of the run (s)
};

}  // namespace apps
