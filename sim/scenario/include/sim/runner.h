#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/odometry.h"
#include "drivers/sim_time.h"
#include "sim/assertion_monitor.h"
#include "sim/scenario.h"
#include "sim/stack_probe.h"
#include "sim/scheduler.h"
#include "sim/sim_sensors.h"
#include "sim/trajectory.h"
#include "sim/world.h"

namespace sim {

// What runs the robot's software in the loop: called once before the run
// with the scheduler (register clients after the sensors'), the sensors'
// drivers and the world (for its clock only). It returns where desired
// velocity commands go (the velocity task and command events; an empty
// function sends them to the base directly) and, optionally, a probe of
// what the stack reports, for assertions on perception.
using DesiredCommandSink = std::function<void(const drivers::VelocityCommand&)>;
struct StackAttachment {
  DesiredCommandSink desired;
  const StackProbe* probe = nullptr;  // owned by the attacher; outlives the run
  // Why the stack can no longer run (a stack process that stopped
  // answering); empty while it runs. The run ends at the next 10 ms, marked
  // aborted, and its outputs are written as at a normal end.
  std::function<std::string()> lost;
  // Called once when the run has ended (a stack process is told to exit).
  std::function<void(drivers::TimeNs)> finish;
};
using AttachStack = std::function<StackAttachment(Scheduler*, SimSensors*, const World&)>;

struct RunOptions {
  bool record_step_hashes = false;                                // keep the hash after every physics step
  int threads = 1;                                                // for ray casting; results do not depend on it
  AttachStack attach_stack;                                       // empty: no robot software (the command drives the base)
  drivers::TimeNs trajectory_period_ns = 100 * drivers::kNsPerMillisecond;  // sampling of the trajectory (ns)
  std::optional<std::uint64_t> seed;                              // overrides the scenario's (trials)
  // Snapshots (requested ones, and one at each failed assertion) and pixel
  // counts; empty hooks: no renderer, requested snapshots are skipped.
  std::function<SnapshotHooks(const World&)> make_snapshot_hooks;
  // A negative control: the stack runs, but every velocity command (the
  // stack's, the task's, a command event's) is replaced by zero before the
  // base acts on it, so a suite whose verdicts mean anything fails.
  bool motionless = false;
  // Told around every scheduler client's tick (Scheduler::Observer): a
  // profiler's hook, which must not change the run.
  Scheduler::Observer tick_observer;
};

struct EventRecord {
  drivers::TimeNs stamp_ns = 0;  // (ns)
  std::string text;
};

struct SnapshotRecord {
  drivers::TimeNs stamp_ns = 0;  // (ns)
  std::string name;
  std::string file;              // as the hook wrote it (empty: not written)
};

struct RunResult {
  bool passed = true;                    // every check held
  std::vector<std::string> failures;     // what did not hold, with sim times
  std::vector<AssertionResult> assertions;  // in file order
  std::vector<SnapshotRecord> snapshots;    // requested ones, in the order taken
  drivers::TimeNs goal_time_ns = -1;        // when every goal (reaches_goal, ends_at, ends_at_viewpoint) first held (ns); -1: never, or no goal
  std::uint64_t seed = 0;                   // the seed run
  std::uint64_t final_hash = 0;          // state hash after the last step
  drivers::TimeNs sim_time_ns = 0;       // simulated time reached (ns)
  std::int64_t steps = 0;                // physics steps taken
  std::vector<std::uint64_t> step_hashes;  // one per step when recorded
  std::vector<TrajectorySample> trajectory;
  std::vector<EventRecord> events;
  std::vector<std::string> touched;      // bodies the robot touched at some step, in first-touch order
  std::string left_world;                // the body that fell out of the world and ended the run (empty: none)
  std::string aborted;                   // why the run was cut short (the stack process was lost); empty: it ran to its end
  std::uint64_t sensor_hash = 0;         // over every sensor message produced
  std::uint64_t command_hash = 0;        // over every velocity command the base received (SimSensors::command_hash)
  std::int64_t commands = 0;             // velocity commands the base received from the stack
  std::int64_t laser_scans = 0;          // produced
  std::int64_t stereo_frames = 0;        // produced
};

// Runs a scenario in lockstep: physics, the velocity command, scripted events
// and recorders as scheduler clients on the sim clock, to the scenario's
// duration, or until a body falls out of the world (then the robot's fall is
// a failed `stays_in_world` result, another body's an event, and the
// result is collected as at a normal end). Deterministic: the
// same scenario gives the same result, bit for bit. The world stays
// readable after the run (for snapshots and reports).
class ScenarioRunner {
 public:
  ScenarioRunner(const Scenario& scenario, const RunOptions& options = {});
  ~ScenarioRunner();
  ScenarioRunner(const ScenarioRunner&) = delete;
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  // Runs to the scenario's end and returns what happened.
  const RunResult& run();
  const RunResult& result() const { return result_; }
  const World& world() const { return *world_; }
  SimSensors* sensors() { return sensors_.get(); }  // null without a robot

 private:
  const Scenario& scenario_;
  std::uint64_t seed_;
  RunOptions options_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SimSensors> sensors_;
  RunResult result_;
};

// ScenarioRunner(scenario, options).run(), for callers that need only the result.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace sim
