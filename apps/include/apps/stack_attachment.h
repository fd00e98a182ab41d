#pragma once
#include <memory>

#include "rosio/ros_config.h"
#include "rosio/sim_node.h"
#include "rosio/wire_drivers.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "sim/stack_probe.h"
#include "stack/reactive_stack.h"
#include "stack/viewpoint_stack.h"

namespace apps {

// The robot software of one run, kept alive for the run's length (and for
// the snapshots' overlays after it).
struct AttachedStack {
  std::unique_ptr<stack::ReactiveStack> reactive;    // in-process
  std::unique_ptr<stack::ViewpointStack> viewpoint;  // in-process
  std::unique_ptr<rosio::WireDrivers> wire;          // the drivers it runs on, in wire mode
  std::unique_ptr<rosio::SimNode> node;              // the simulator's ROS side, with the stack in another process
  std::unique_ptr<sim::StackProbe> probe;
  std::string lost;                                  // why the stack process was lost (empty: it was not)
};

// How the stack reaches the simulated drivers (docs/ros.md):
//   in_process  its objects call the sim drivers directly (the default);
//   wire        the same, through exactly the conversions of the ROS
//               messages (float32 scan fields, yaw as a quaternion, ...);
//   ros         the stack is another process (nodsim-stack) on ROS topics,
//               in lockstep: bit for bit the wire mode's run.
struct StackLinkOptions {
  enum class Mode { kInProcess, kWire, kRos };
  Mode mode = Mode::kInProcess;
  rosio::RosConfig ros;  // topics, lockstep, time-outs (ros)
  std::string record;    // ros: write every message to this bag (empty: none)
};

// Puts the robot software a scenario's `stack:` names into the loop; it
// ticks every millisecond after the sensors and talks to the sim drivers
// only.
//   stack: {reactive: {...}}   the first paper's reactive stack, fed the velocity task as desired motion
//   stack: {viewpoint: {...}}  the second paper's stack, driving to the goal task or a viewpoint
// The configuration is validated here (file:line errors), before the run.
sim::AttachStack attach_stack(const sim::Scenario& scenario, AttachedStack* holder, const StackLinkOptions& link = {});

}  // namespace apps
