#include "sim/runner.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "nearest_body.h"
#include "out_of_world.h"
#include "sim/scheduler.h"
#include "sim/state_hasher.h"

namespace sim {
namespace {

// How often the run checks for bodies that fell out of the world, and the
// chunks it runs the clock in so that it can end right after one did.
constexpr drivers::TimeNs kBoundsPeriodNs = 10 * drivers::kNsPerMillisecond;
// end_on_goal looks at the goals this often (ns).
constexpr drivers::TimeNs kGoalCheckNs = 100 * drivers::kNsPerMillisecond;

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

namespace {

// One run of a scenario: the scheduler's clients, registered in a fixed
// order (clients due at the same time tick in that order), then the clock
// run to the end, then the result collected. Only physics and the scripted
// events write to the world; the recorders, the monitor, the stack status
// and the snapshot hooks read it through a const view.
class RunSession {
 public:
  RunSession(const Scenario& scenario, const RunOptions& options, World* world, SimSensors* sensors, RunResult* result)
      : scenario_(scenario), options_(options), world_(*world), view_(*world), sensors_(sensors), result_(*result) {}
  RunSession(const RunSession&) = delete;  // the clients hold references into it
  RunSession& operator=(const RunSession&) = delete;

  void run() {
    if (options_.tick_observer) scheduler_.set_observer(options_.tick_observer);
    add_physics();
    add_world_bounds();
    attach_stack();
    add_readers();
    add_events();
    add_timed_snapshots();
    run_clock();
    collect();
  }

 private:
  // Bodies an event is moving at a set velocity, until their end time.
  struct ActiveMove {
    const MoveEvent* move;
    drivers::TimeNs until_ns;
  };

  // Physics first: any client ticking at t sees the world stepped to t. A
  // motionless run zeroes the command before each step: whatever the stack
  // or the task sent since, the base never acts on it.
  void add_physics() {
    if (options_.motionless) result_.events.push_back({0, "motionless: every velocity command is replaced by zero (a negative control)"});
    scheduler_.add_periodic("physics", scenario_.step_ns, scenario_.step_ns, [this](const Tick& tick) {
      if (options_.motionless && world_.has_robot()) world_.set_velocity_command(drivers::VelocityCommand{});
      for (const auto& m : moves_) {
        if (tick.now_ns <= m.until_ns) {
          world_.set_body_velocity(m.move->body, {m.move->velocity_mps.x(), m.move->velocity_mps.y(), 0.0}, Eigen::Vector3d::Zero());
        }
      }
      world_.step();
      if (world_.has_robot() && world_.base_watchdog_stopped() != watchdog_) {
        watchdog_ = !watchdog_;
        result_.events.push_back({tick.now_ns, watchdog_ ? "base: no velocity command for the drive's command_timeout, braking to a stop"
                                                         : "base: commands again"});
      }
      if (options_.record_step_hashes) result_.step_hashes.push_back(world_.state_hash());
      std::vector<std::string> contacts = world_.robot_contacts();
      for (const auto& b : contacts) {
        if (std::find(result_.touched.begin(), result_.touched.end(), b) == result_.touched.end()) result_.touched.push_back(b);
      }
      if (monitor_) monitor_->after_step(contacts);
    });
  }

  // A body below the lowest floor by more than the scenario's depth ends the
  // run (run_clock stops after this tick): the robot's fall as a failed
  // assertion-style result, another body's as an event.
  void add_world_bounds() {
    bounds_ = std::make_unique<OutOfWorldWatch>(view_, scenario_.lowest_floor_z_m, scenario_.out_of_world_depth_m);
    scheduler_.add_periodic("world_bounds", kBoundsPeriodNs, kBoundsPeriodNs, [this](const Tick& tick) {
      if (!result_.left_world.empty()) return;
      const std::optional<BodyExit> exit = bounds_->check();
      if (!exit) return;
      result_.left_world = exit->body;
      const std::string what = bounds_->describe(*exit, tick.now_ns);
      result_.events.push_back({tick.now_ns, what + "; the run ends"});
      if (exit->is_robot) fell_out_ = AssertionResult{"stays_in_world", 0, false, what, tick.now_ns, "", {}};
    });
  }

  // The sensors' clients, then the stack's; velocity commands go where the stack says.
  void attach_stack() {
    if (sensors_) sensors_->register_clients(&scheduler_, scenario_.step_ns);
    if (sensors_ && options_.attach_stack) stack_ = options_.attach_stack(&scheduler_, sensors_, view_);
    desired_ = stack_.desired;
    if (!desired_) {
      desired_ = [this](const drivers::VelocityCommand& c) {
        task_command_ = c;
        world_.set_velocity_command(c);
      };
      // Without a stack the task is the base's only client: it repeats its
      // command, as a teleoperation node does, so a base with a watchdog
      // (robot.yaml drive.command_timeout) keeps following it.
      const drivers::TimeNs timeout = scenario_.robot ? scenario_.robot->drive.command_timeout_ns : 0;
      if (timeout > 0 && world_.has_robot()) {
        const drivers::TimeNs period = std::max<drivers::TimeNs>(scenario_.step_ns, timeout / 2);
        scheduler_.add_periodic("task", period, period, [this](const Tick&) { world_.set_velocity_command(task_command_); });
      }
    }
    if (options_.make_snapshot_hooks) hooks_ = options_.make_snapshot_hooks(view_);
  }

  // The initial command, then the clients that only read the world:
  // trajectory, assertions, the stack's status.
  void add_readers() {
    const World& view = view_;
    if (view.has_robot()) {
      desired_(initial_command(scenario_));
      nearest_ = std::make_unique<NearestBody>(view, scenario_.floors);
      if (scenario_.sensors.laser_enabled && view.robot_has_joint(scenario_.sensors.laser.tilt_joint)) pitch_joint_ = scenario_.sensors.laser.tilt_joint;
      scheduler_.add_periodic("trajectory", options_.trajectory_period_ns, 0, [this, &view](const Tick& tick) {
        TrajectorySample s{tick.now_ns, view.robot_state(), view.odometry()};
        s.clearance_m = nearest_->clearance();
        if (!pitch_joint_.empty()) s.laser_pitch_rad = view.robot_joint_position(pitch_joint_);
        result_.trajectory.push_back(s);
      });
      if (!scenario_.assertions.empty()) {
        monitor_ = std::make_unique<AssertionMonitor>(scenario_, view, stack_.probe, hooks_);
        scheduler_.add_periodic("assertions", AssertionMonitor::kPollPeriodNs, AssertionMonitor::kPollPeriodNs,
                                [this](const Tick&) { monitor_->poll(); });
      }
    }
    if (stack_.probe != nullptr) {
      scheduler_.add_periodic("stack_status", 100 * drivers::kNsPerMillisecond, 0,
                              [&result = result_, probe = stack_.probe, last = std::string()](const Tick& tick) mutable {
                                std::string now = probe->status();
                                if (now == last) return;
                                result.events.push_back({tick.now_ns, "stack: " + now});
                                last = std::move(now);
                              });
    }
  }

  void take_snapshot(const SnapshotRequest& r, drivers::TimeNs now) {
    const std::string file = hooks_.snapshot ? hooks_.snapshot(r.name, r.camera, nullptr) : std::string();
    result_.snapshots.push_back({now, r.name, file});
  }

  // Each scripted event at its time, logged, with the snapshots that fire on it.
  void add_events() {
    for (const auto& event : scenario_.events) {
      scheduler_.add_once("event", event.at_ns, [this, e = &event](const Tick& tick) {
        if (const auto* j = std::get_if<SetJointEvent>(&e->action)) {
          world_.set_joint_target(j->model, j->joint, j->position);
        } else if (const auto* c = std::get_if<CommandEvent>(&e->action)) {
          if (world_.has_robot()) desired_(c->command);
        } else if (const auto* p = std::get_if<PlaceEvent>(&e->action)) {
          world_.set_body_pose(p->body, p->pose);
        } else {
          const auto& m = std::get<MoveEvent>(e->action);
          moves_.push_back({&m, tick.now_ns + m.duration_ns});
        }
        result_.events.push_back({tick.now_ns, describe(*e)});
        for (const auto& r : scenario_.snapshots) {
          if (!r.on_event.empty() && r.on_event == e->name) take_snapshot(r, tick.now_ns);
        }
      });
    }
  }

  void add_timed_snapshots() {
    for (const auto& r : scenario_.snapshots) {
      if (r.at_ns >= 0) scheduler_.add_once("snapshot", r.at_ns, [this, req = &r](const Tick& tick) { take_snapshot(*req, tick.now_ns); });
    }
  }

  // In chunks, to stop once a body left the world or (end_on_goal) every
  // goal held. Chunks change nothing: every client ticks at its own exact times.
  void run_clock() {
    const bool end_on_goal = monitor_ && scenario_.end_on_goal;
    while (scheduler_.now_ns() < scenario_.duration_ns && result_.left_world.empty()) {
      if (end_on_goal && scheduler_.now_ns() % kGoalCheckNs == 0 && monitor_->goal_time_ns() >= 0) break;
      if (stack_.lost) {
        result_.aborted = stack_.lost();
        if (!result_.aborted.empty()) {
          result_.events.push_back({scheduler_.now_ns(), "aborted: " + result_.aborted});
          break;
        }
      }
      scheduler_.run_until(std::min(scenario_.duration_ns, scheduler_.now_ns() + kBoundsPeriodNs));
    }
  }

  // Clock, hashes and counts, the assertions' verdicts, then a check that physics stayed finite.
  void collect() {
    RunResult& result = result_;
    result.sim_time_ns = view_.time_ns();
    result.steps = view_.steps();
    result.final_hash = view_.state_hash();
    if (sensors_) {
      result.sensor_hash = sensors_->output_hash();
      result.command_hash = sensors_->command_hash();
      result.commands = sensors_->commands_received();
      result.laser_scans = sensors_->scans_produced();
      result.stereo_frames = sensors_->frames_produced();
    }
    if (monitor_) {
      monitor_->finish();
      result.assertions = monitor_->results();
      result.goal_time_ns = monitor_->goal_time_ns();
    }
    if (stack_.finish) stack_.finish(view_.time_ns());
    if (fell_out_) result.assertions.push_back(*fell_out_);
    if (!result.aborted.empty()) {
      result.passed = false;
      result.failures.push_back("aborted at t=" + std::to_string(drivers::ns_to_seconds(view_.time_ns())) + " s: " + result.aborted);
    }
    for (const auto& a : result.assertions) {
      if (a.passed) continue;
      result.passed = false;
      const std::string where = a.line > 0 ? " (" + scenario_.source.filename().string() + ":" + std::to_string(a.line) + ")" : "";
      result.failures.push_back(a.kind + where + ": " + a.message);
    }
    for (const auto& name : view_.body_names()) {
      const BodyState s = view_.body_state(name);
      if (!s.pose.matrix().allFinite() || !s.linear_velocity.allFinite() || !s.angular_velocity.allFinite()) {
        result.passed = false;
        result.failures.push_back("physics diverged: body '" + name + "' has a non-finite state at t=" +
                                  std::to_string(drivers::ns_to_seconds(result.sim_time_ns)) + " s");
      }
    }
  }

  const Scenario& scenario_;
  const RunOptions& options_;
  World& world_;       // written by physics and the scripted events only
  const World& view_;  // what every other client reads
  SimSensors* sensors_;
  RunResult& result_;
  Scheduler scheduler_;
  std::vector<ActiveMove> moves_;
  StackAttachment stack_;
  DesiredCommandSink desired_;
  drivers::VelocityCommand task_command_;  // the task's latest command, without a stack
  bool watchdog_ = false;                  // the base's watchdog has stopped it
  SnapshotHooks hooks_;
  std::unique_ptr<AssertionMonitor> monitor_;
  std::unique_ptr<OutOfWorldWatch> bounds_;
  std::unique_ptr<NearestBody> nearest_;  // for the trajectory's clearance
  std::string pitch_joint_;               // the laser's tilt joint, when the robot has one
  std::optional<AssertionResult> fell_out_;  // the robot fell out of the world
};

}  // namespace

const RunResult& ScenarioRunner::run() {
  result_ = RunResult{};
  result_.seed = seed_;
  RunSession session(scenario_, options_, world_.get(), sensors_.get(), &result_);
  session.run();
  return result_;
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  ScenarioRunner runner(scenario, options);
  return runner.run();
}

}  // namespace sim
