#pragma once
#include <vector>

#include "render/overlays.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "apps/stack_attachment.h"

namespace apps {

// What a snapshot draws over the world: the driven path and, from the
// stack, the reactive stack's classified last scan and virtual maps, or the
// viewpoint stack's costmap, detected objects, goal and planned path. The
// stack keeps its maps in base_link or odometry; they are put in the world
// with the true pose (base_link) or the start pose (odometry), so a
// snapshot shows perception and odometry errors as they are.
render::Overlays stack_overlays(const AttachedStack& stack, const sim::Scenario& scenario, const sim::World& world,
                                const std::vector<sim::TrajectorySample>& trajectory);

}  // namespace apps
