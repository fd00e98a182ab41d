#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "drivers/sim_time.h"
#include "sim/assertions.h"
#include "sim/scenario.h"
#include "sim/snapshot_hooks.h"
#include "sim/stack_probe.h"
#include "sim/world.h"

namespace sim {

// What every judge reads the run through; all of it read-only.
struct JudgeContext {
  const Scenario& scenario;
  const World& world;
  const StackProbe* probe;      // null: no stack attached
  const SnapshotHooks& hooks;   // empty: no renderer
};

// What a judge sees after a physics step.
struct StepInfo {
  drivers::TimeNs now_ns;                     // sim time after the step (ns)
  const std::vector<std::string>& contacts;   // bodies the robot touches now
};

// What a judge sees at a poll.
struct PollInfo {
  drivers::TimeNs now_ns = 0;                                     // (ns)
  Eigen::Isometry3d robot_pose = Eigen::Isometry3d::Identity();  // base_link in the world (m)
  bool read_reports = false;  // the stack's reports are due (they change at the stack's rates, not every poll)
};

// The one result of one assertion. The first pass() or fail() decides it;
// later calls change nothing.
class Verdict {
 public:
  Verdict(AssertionResult* result, const JudgeContext* context) : result_(result), context_(context) {}

  bool decided() const { return decided_; }
  void pass(const std::string& message);
  // Appends when and where ("at t=... s, robot at ..."); with a renderer,
  // takes a snapshot of the moment and names it in the message.
  void fail(const std::string& message);
  // A picture behind the decision (visible: what the camera saw); a
  // failure's own snapshot replaces it.
  void attach_snapshot(std::string file) { result_->snapshot = std::move(file); }
  // What the assertion is about, for pictures: a judge adds what it learns
  // only as it runs (the body touched, the viewpoint computed) before it
  // fails, so the failure's snapshot shows it.
  AssertionFigure& figure() { return result_->figure; }

 private:
  std::string where() const;

  AssertionResult* result_;
  const JudgeContext* context_;
  bool decided_ = false;
};

// Judges one assertion while the scenario runs, from ground truth (and the
// stack's reports for detects / obstacle_at). Lifecycle, in this order; a
// decided judge is called no more:
//   construction  (AssertionKind::make_judge) before the first step. Throws
//                 config::LoadError when the run cannot be judged
//                 (stops_before_edge: an edge the robot starts on).
//   initialize()  once every judge exists; may decide at once (detects: the
//                 stack reports no objects).
//   on_step()     after every physics step, with the robot's contacts.
//   on_poll()     on the sim clock every AssertionMonitor::kPollPeriodNs,
//                 and once more at the end.
//   on_finish()   at the end, after that last poll; must decide.
// The defaults do nothing, except on_finish(), which fails as undecided.
// Goals (reaches_goal, ends_at, ends_at_viewpoint) also say when they first
// held: a trial's execution time is when every goal had (Table 3).
class Judge {
 public:
  virtual ~Judge() = default;
  virtual void initialize(Verdict&) {}
  virtual void on_step(const StepInfo&, Verdict&) {}
  virtual void on_poll(const PollInfo&, Verdict&) {}
  virtual void on_finish(Verdict& verdict) { verdict.fail("undecided at the end of the run"); }
  // Whether this judge is a goal the execution time (and end_on_goal) waits for.
  virtual bool is_goal() const { return false; }
  // When the goal first held (ns); -1: not (yet). reaches_goal knows it as
  // it happens; the ends_at kinds after their on_finish (the pose they judge
  // may be known only then).
  virtual drivers::TimeNs goal_met_ns() const { return -1; }
};

}  // namespace sim
