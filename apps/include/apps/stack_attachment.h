#pragma once
#include <memory>

#include "sim/runner.h"
#include "sim/scenario.h"
#include "sim/stack_probe.h"
#include "stack/reactive_stack.h"
#include "stack/viewpoint_stack.h"

namespace apps {

// The robot software of one run, kept alive for the run's length (and for
// the snapshots' overlays after it).
struct AttachedStack {
  std::unique_ptr<stack::ReactiveStack> reactive;
  std::unique_ptr<stack::ViewpointStack> viewpoint;
  std::unique_ptr<sim::StackProbe> probe;
};

// Puts the robot software a scenario's `stack:` names into the loop; it
// ticks every millisecond after the sensors and talks to the sim drivers
// only.
//   stack: {reactive: {...}}   the first paper's reactive stack, fed the velocity task as desired motion
//   stack: {viewpoint: {...}}  the second paper's stack, driving to the goal task or a viewpoint
// The configuration is validated here (file:line errors), before the run.
sim::AttachStack attach_stack(const sim::Scenario& scenario, AttachedStack* holder);

}  // namespace apps
