#pragma once
#include <filesystem>
#include <vector>

#include "sim/runner.h"
#include "sim/world.h"

namespace apps {

// A top-down plot of the world as it is now: every collision shape's
// footprint in its material's colour (brighter the taller), the robot's
// driven trajectory on top. For reports; the 3D renderer is a later issue.
// Same world state => same PNG bytes.
void write_plan_view_png(const std::filesystem::path& file, const sim::World& world,
                         const std::vector<sim::TrajectorySample>& trajectory, int pixels_per_metre = 60);

}  // namespace apps
