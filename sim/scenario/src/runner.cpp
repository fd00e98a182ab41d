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
  if (!e.name.empty()) out << e.name << ": ";
  if (const auto* j = std::get_if<SetJointEvent>(&e.action)) {
    out << "set_joint " << j->model << "/" << j->joint << " -> " << j->position;
  } else if (const auto* c = std::get_if<CommandEvent>(&e.action)) {
    out << "command linear=" << c->command.linear_mps << " m/s angular=" << c->command.angular_radps << " rad/s";
  } else if (const auto* p = std::get_if<PlaceEvent>(&e.action)) {
    out << "place " << p->body << " at (" << p->pose.translation().x() << ", " << p->pose.translation().y() << ", "
        << p->pose.translation().z() << ")";
  } else {
    const auto& m = std::get<MoveEvent>(e.action);
    out << "move " << m.body << " at (" << m.velocity_mps.x() << ", " << m.velocity_mps.y() << ") m/s for "
        << drivers::ns_to_seconds(m.duration_ns) << " s";
  }
  return out.str();
}

}  // namespace

ScenarioRunner::ScenarioRunner(const Scenario& scenario, const RunOptions& options)
    : scenario_(scenario),
      seed_(options.seed.value_or(scenario.seed)),
      options_(options),
      world_(std::make_unique<World>(*scenario.world, scenario.robot.get(),
                                     RobotPlacement{scenario.start, scenario.start_floor_z_m},
                                     WorldOptions{scenario.step_ns})) {
  if (world_->has_robot()) sensors_ = std::make_unique<SimSensors>(world_.get(), scenario.sensors, seed_, options.threads);
}

ScenarioRunner::~ScenarioRunner() = default;

const RunResult& ScenarioRunner::run() {
  World& world = *world_;
  RunResult& result = result_;
  const RunOptions& options = options_;
  const Scenario& scenario = scenario_;
  result = RunResult{};
  result.seed = seed_;
  Scheduler scheduler;
  // Bodies an event is moving at a set velocity, until their end time.
  struct ActiveMove {
    const MoveEvent* move;
    drivers::TimeNs until_ns;
  };
  std::vector<ActiveMove> moves;
  std::unique_ptr<AssertionMonitor> monitor;
  // Physics first: any client ticking at t sees the world stepped to t.
  scheduler.add_periodic("physics", scenario.step_ns, scenario.step_ns, [&](const Tick& tick) {
    for (const auto& m : moves) {
      if (tick.now_ns <= m.until_ns) {
        world.set_body_velocity(m.move->body, {m.move->velocity_mps.x(), m.move->velocity_mps.y(), 0.0}, Eigen::Vector3d::Zero());
      }
    }
    world.step();
    if (options.record_step_hashes) result.step_hashes.push_back(world.state_hash());
    std::vector<std::string> contacts = world.robot_contacts();
    for (const auto& b : contacts) {
      if (std::find(result.touched.begin(), result.touched.end(), b) == result.touched.end()) result.touched.push_back(b);
    }
    if (monitor) monitor->after_step(contacts);
  });
  if (sensors_) sensors_->register_clients(&scheduler, scenario.step_ns);
  StackAttachment stack;
  if (sensors_ && options.attach_stack) stack = options.attach_stack(&scheduler, sensors_.get(), world);
  DesiredCommandSink desired = stack.desired;
  if (!desired) desired = [&world](const drivers::VelocityCommand& c) { world.set_velocity_command(c); };
  SnapshotHooks hooks;
  if (options.make_snapshot_hooks) hooks = options.make_snapshot_hooks(world);
  const auto take_snapshot = [&](const SnapshotRequest& r, drivers::TimeNs now) {
    const std::string file = hooks.snapshot ? hooks.snapshot(r.name, r.camera) : std::string();
    result.snapshots.push_back({now, r.name, file});
  };
  if (world.has_robot()) {
    desired(initial_command(scenario));
    scheduler.add_periodic("trajectory", options.trajectory_period_ns, 0, [&](const Tick& tick) {
      result.trajectory.push_back({tick.now_ns, world.robot_state(), world.odometry()});
    });
    if (!scenario.assertions.empty()) {
      monitor = std::make_unique<AssertionMonitor>(scenario, world, stack.probe, hooks);
      scheduler.add_periodic("assertions", AssertionMonitor::kPollPeriodNs, AssertionMonitor::kPollPeriodNs,
                             [&](const Tick&) { monitor->poll(); });
    }
  }
  if (stack.probe != nullptr) {
    scheduler.add_periodic("stack_status", 100 * drivers::kNsPerMillisecond, 0, [&result, probe = stack.probe, last = std::string()](const Tick& tick) mutable {
      std::string now = probe->status();
      if (now == last) return;
      result.events.push_back({tick.now_ns, "stack: " + now});
      last = std::move(now);
    });
  }
  for (const auto& event : scenario.events) {
    scheduler.add_once("event", event.at_ns, [&, e = &event](const Tick& tick) {
      if (const auto* j = std::get_if<SetJointEvent>(&e->action)) {
        world.set_joint_target(j->model, j->joint, j->position);
      } else if (const auto* c = std::get_if<CommandEvent>(&e->action)) {
        if (world.has_robot()) desired(c->command);
      } else if (const auto* p = std::get_if<PlaceEvent>(&e->action)) {
        world.set_body_pose(p->body, p->pose);
      } else {
        const auto& m = std::get<MoveEvent>(e->action);
        moves.push_back({&m, tick.now_ns + m.duration_ns});
      }
      result.events.push_back({tick.now_ns, describe(*e)});
      for (const auto& r : scenario.snapshots) {
        if (!r.on_event.empty() && r.on_event == e->name) take_snapshot(r, tick.now_ns);
      }
    });
  }
  for (const auto& r : scenario.snapshots) {
    if (r.at_ns >= 0) scheduler.add_once("snapshot", r.at_ns, [&, req = &r](const Tick& tick) { take_snapshot(*req, tick.now_ns); });
  }
  if (monitor && scenario.end_on_goal) {
    // Chunks change nothing: every client ticks at its own exact times.
    while (scheduler.now_ns() < scenario.duration_ns && monitor->goal_time_ns() < 0) {
      scheduler.run_until(std::min(scenario.duration_ns, scheduler.now_ns() + 100 * drivers::kNsPerMillisecond));
    }
  } else {
    scheduler.run_until(scenario.duration_ns);
  }

  result.sim_time_ns = world.time_ns();
  result.steps = world.steps();
  result.final_hash = world.state_hash();
  if (sensors_) {
    result.sensor_hash = sensors_->output_hash();
    result.laser_scans = sensors_->scans_produced();
    result.stereo_frames = sensors_->frames_produced();
  }
  if (monitor) {
    monitor->finish();
    result.assertions = monitor->results();
    result.goal_time_ns = monitor->goal_time_ns();
    for (const auto& a : result.assertions) {
      if (a.passed) continue;
      result.passed = false;
      result.failures.push_back(a.kind + " (" + scenario.source.filename().string() + ":" + std::to_string(a.line) + "): " + a.message);
    }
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
