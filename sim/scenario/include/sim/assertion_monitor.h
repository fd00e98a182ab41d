#pragma once
#include <memory>
#include <string>
#include <vector>

#include "drivers/sim_time.h"
#include "sim/assertions.h"
#include "sim/judge.h"
#include "sim/scenario.h"
#include "sim/snapshot_hooks.h"
#include "sim/stack_probe.h"
#include "sim/world.h"

namespace sim {

// Judges a scenario's assertions while it runs: one Judge per assertion,
// made from its kind's row in assertion_kinds(). Lifecycle: the constructor
// makes every judge (and may throw config::LoadError) and then initializes
// them; after_step() after every physics step; poll() on the sim clock
// (kPollPeriodNs); finish() once at the end (a last poll, then each judge's
// on_finish); then results(). A failure is decided at the sim time it
// happens and triggers a snapshot of that moment.
class AssertionMonitor {
 public:
  AssertionMonitor(const Scenario& scenario, const World& world, const StackProbe* probe, SnapshotHooks hooks);
  AssertionMonitor(const AssertionMonitor&) = delete;  // the judges hold references into it
  AssertionMonitor& operator=(const AssertionMonitor&) = delete;
  ~AssertionMonitor();

  void after_step(const std::vector<std::string>& contacts);
  void poll();
  void finish();

  const std::vector<AssertionResult>& results() const { return results_; }
  bool passed() const;
  // First sim time at which every goal assertion (reaches_goal, ends_at,
  // ends_at_viewpoint) had held (ns); -1 if not all did, or there is none.
  // The ends_at kinds know theirs only after finish().
  drivers::TimeNs goal_time_ns() const { return goal_time_ns_; }

  static constexpr drivers::TimeNs kPollPeriodNs = 10 * drivers::kNsPerMillisecond;

 private:
  void update_goal_time();

  SnapshotHooks hooks_;
  JudgeContext context_;
  std::vector<AssertionResult> results_;   // in file order
  std::vector<Verdict> verdicts_;          // one per result, deciding it
  std::vector<std::unique_ptr<Judge>> judges_;
  drivers::TimeNs goal_time_ns_ = -1;
  drivers::TimeNs next_report_poll_ns_ = 0;
};

}  // namespace sim
