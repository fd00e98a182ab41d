#pragma once
#include <limits>

#include "drivers/odometry.h"
#include "drivers/sim_time.h"
#include "sim/world.h"

namespace sim {

// One sample of a run's trajectory: the truth and what the wheels report.
// A plain header of the world library, so the renderer can draw a driven
// path without seeing the scenario runner.
struct TrajectorySample {
  drivers::TimeNs stamp_ns = 0;  // (ns)
  BodyState robot;               // true base_link state
  drivers::Odometry odometry;    // what the wheels report
  double clearance_m = std::numeric_limits<double>::quiet_NaN();      // to the nearest body but the floors (m); NaN: none within reach
  double laser_pitch_rad = std::numeric_limits<double>::quiet_NaN();  // the nodding laser's tilt joint (rad); NaN: no laser
};

}  // namespace sim
