#include "sim/runner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/scheduler.h"
#include "sim/state_hasher.h"

namespace sim {
namespace {

std::string describe(const ScenarioEvent& e) {
  std::ostringstream out;
  if (const auto* j = std::get_if<SetJointEvent>(&e.action)) {
    out << "set_joint " << j->model << "/" << j->joint << " -> " << j->position;
  } else {
    const auto& c = std::get<CommandEvent>(e.action).command;
    out << "command linear=" << c.linear_mps << " m/s angular=" << c.angular_radps << " rad/s";
  }
  return out.str();
}

}  // namespace

ScenarioRunner::ScenarioRunner(const Scenario& scenario, const RunOptions& options)
    : scenario_(scenario),
      options_(options),
      world_(std::make_unique<World>(*scenario.world, scenario.robot.get(),
                                     RobotPlacement{scenario.start, scenario.start_floor_z_m},
                                     WorldOptions{scenario.step_ns})) {
  if (world_->has_robot()) sensors_ = std::make_unique<SimSensors>(world_.get(), scenario.sensors, scenario.seed, options.threads);
}

ScenarioRunner::~ScenarioRunner() = default;

const RunResult& ScenarioRunner::run() {
  World& world = *world_;
  RunResult& result = result_;
  const RunOptions& options = options_;
  const Scenario& scenario = scenario_;
  result = RunResult{};
  Scheduler scheduler;
  // Physics first: any client ticking at t sees the world stepped to t.
  scheduler.add_periodic("physics", scenario.step_ns, scenario.step_ns, [&](const Tick&) {
    world.step();
    if (options.record_step_hashes) result.step_hashes.push_back(world.state_hash());
    for (auto& b : world.robot_contacts()) {
      if (std::find(result.touched.begin(), result.touched.end(), b) == result.touched.end()) result.touched.push_back(std::move(b));
    }
  });
  if (sensors_) sensors_->register_clients(&scheduler, scenario.step_ns);
  DesiredCommandSink desired;
  if (sensors_ && options.attach_stack) desired = options.attach_stack(&scheduler, sensors_.get(), world);
  if (!desired) desired = [&world](const drivers::VelocityCommand& c) { world.set_velocity_command(c); };
  if (world.has_robot()) {
    drivers::VelocityCommand initial = scenario.command;
    initial.stamp_ns = 0;
    desired(initial);
    scheduler.add_periodic("trajectory", options.trajectory_period_ns, 0, [&](const Tick& tick) {
      result.trajectory.push_back({tick.now_ns, world.robot_state(), world.odometry()});
    });
  }
  for (const auto& event : scenario.events) {
    scheduler.add_once("event", event.at_ns, [&world, &result, &event, &desired](const Tick& tick) {
      if (const auto* j = std::get_if<SetJointEvent>(&event.action)) {
        world.set_joint_target(j->model, j->joint, j->position);
      } else if (world.has_robot()) {
        desired(std::get<CommandEvent>(event.action).command);
      }
      result.events.push_back({tick.now_ns, describe(event)});
    });
  }
  scheduler.run_until(scenario.duration_ns);

  result.sim_time_ns = world.time_ns();
  result.steps = world.steps();
  result.final_hash = world.state_hash();
  if (sensors_) {
    result.sensor_hash = sensors_->output_hash();
    result.laser_scans = sensors_->scans_produced();
    result.stereo_frames = sensors_->frames_produced();
  }
  for (const auto& name : world.body_names()) {
    const BodyState s = world.body_state(name);
    if (!s.pose.matrix().allFinite() || !s.linear_velocity.allFinite() || !s.angular_velocity.allFinite()) {
      result.passed = false;
      result.failures.push_back("physics diverged: body '" + name + "' has a non-finite state at t=" +
                                std::to_string(drivers::ns_to_seconds(result.sim_time_ns)) + " s");
    }
  }
  return result;
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  ScenarioRunner runner(scenario, options);
  return runner.run();
}

}  // namespace sim
