#pragma once
// What a picture of a run is about, and how its assertions look in it: the
// `top` and `world` cameras frame the robot's path and the geometry the
// assertions name instead of the whole floor, and a failure snapshot draws
// the failed assertion's regions, edges, goals and bodies.
#include <vector>

#include "render/camera.h"
#include "render/overlays.h"
#include "sim/assertions.h"
#include "sim/scenario.h"
#include "sim/trajectory.h"
#include "sim/world.h"

namespace apps {

// The region a picture of the run now should show (m): the path driven so
// far, the robot, the start, every assertion's figure (its bodies where they
// are now) and `failed`'s, with a margin, at least kMinFocusM across; cut
// to the world's visual bounds.
render::Bounds run_focus(const sim::Scenario& scenario, const sim::World& world, const std::vector<sim::TrajectorySample>& trajectory,
                         const sim::AssertionFigure* failed);

// The figure drawn on the floor at `floor_z_m` in the failure colour: regions
// closed, segments, tolerance circles with the goal's heading, and each named
// body's footprint box; and for a top (orthographic, north-up) view a 1 m
// scale bar in its lower left corner (black and white halves of 0.5 m).
void add_figure_overlays(const sim::AssertionFigure& figure, const sim::World& world, double floor_z_m, render::Overlays* out);
void add_scale_bar(const render::CameraSpec& top, double floor_z_m, render::Overlays* out);

constexpr double kMinFocusM = 3.0;     // (m)
constexpr double kFocusMarginM = 0.75;  // (m)

}  // namespace apps
