#pragma once
#include <string>

#include "sim/runner.h"

namespace apps {

// The text files `nodsim run` writes beside summary.json, one per run.

// trajectory.csv: one row per trajectory sample, the true pose and
// velocities and the odometry pose, 9 significant digits.
std::string trajectory_csv(const sim::RunResult& r);
// events.log: "<t_s> <text>" per event, then each failed assertion.
std::string events_log(const sim::RunResult& r);
// step_hashes.txt: the state hash after every physics step, one a line.
std::string step_hashes_text(const sim::RunResult& r);

}  // namespace apps
