#pragma once
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/camera.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace apps {

// A top-down plot of the world as it is now, inside `focus` (null: the whole
// world): every collision shape's footprint in its material's colour
// (brighter the taller), the robot's driven trajectory on top. Same world
// state => same PNG bytes.
void write_plan_view_png(const std::filesystem::path& file, const sim::World& world,
                         const std::vector<sim::TrajectorySample>& trajectory, const render::Bounds* focus = nullptr,
                         int pixels_per_metre = 60);

// The same footprints as data, for a report to draw with a scale and a
// legend: {"focus_m": [[x0, y0], [x1, y1]], "footprints": [{"body", "top_z_m",
// "rgb" (0..1), "hull_m": [[x, y], ...]}]}, lowest first (world, m).
nlohmann::json plan_view_json(const sim::World& world, const render::Bounds& focus);

}  // namespace apps
