#include "sim/assertion_monitor.h"

#include <algorithm>

#include "sim/assertion_kinds.h"

namespace sim {
namespace {

constexpr drivers::TimeNs kReportPollNs = 100 * drivers::kNsPerMillisecond;  // the stack's reports change at its rates

}  // namespace

AssertionMonitor::AssertionMonitor(const Scenario& scenario, const World& world, const StackProbe* probe, SnapshotHooks hooks)
    : hooks_(std::move(hooks)), context_{scenario, world, probe, hooks_} {
  // Every judge is made (a construction check may refuse the scenario)
  // before any decides at initialize() and takes a failure snapshot.
  results_.reserve(scenario.assertions.size());
  verdicts_.reserve(scenario.assertions.size());
  for (const auto& a : scenario.assertions) {
    results_.push_back({a.kind, a.line, true, "", -1, "", assertion_figure(a)});
    verdicts_.emplace_back(&results_.back(), &context_);
    const AssertionKind* kind = find_assertion_kind(a.kind);
    if (kind == nullptr) throw std::invalid_argument("no assertion kind '" + a.kind + "'");
    judges_.push_back(kind->make_judge(a, context_));
  }
  for (std::size_t i = 0; i < judges_.size(); ++i) judges_[i]->initialize(verdicts_[i]);
}

AssertionMonitor::~AssertionMonitor() = default;

void AssertionMonitor::after_step(const std::vector<std::string>& contacts) {
  const StepInfo step{context_.world.time_ns(), contacts};
  for (std::size_t i = 0; i < judges_.size(); ++i) {
    if (!verdicts_[i].decided()) judges_[i]->on_step(step, verdicts_[i]);
  }
}

void AssertionMonitor::poll() {
  PollInfo info;
  info.now_ns = context_.world.time_ns();
  info.robot_pose = context_.world.robot_state().pose;
  info.read_reports = info.now_ns >= next_report_poll_ns_;
  if (info.read_reports) next_report_poll_ns_ = info.now_ns + kReportPollNs;
  for (std::size_t i = 0; i < judges_.size(); ++i) {
    if (!verdicts_[i].decided()) judges_[i]->on_poll(info, verdicts_[i]);
  }
  update_goal_time();
}

// Every goal has held once the last of them did: the execution time is the
// latest of their first times (the same poll the old all-at-once check found).
void AssertionMonitor::update_goal_time() {
  drivers::TimeNs latest = -1;
  for (const auto& j : judges_) {
    if (!j->is_goal()) continue;
    const drivers::TimeNs t = j->goal_met_ns();
    if (t < 0) return;
    latest = std::max(latest, t);
  }
  goal_time_ns_ = latest;
}

void AssertionMonitor::finish() {
  poll();
  for (std::size_t i = 0; i < judges_.size(); ++i) {
    if (!verdicts_[i].decided()) judges_[i]->on_finish(verdicts_[i]);
  }
  update_goal_time();
}

bool AssertionMonitor::passed() const {
  return std::all_of(results_.begin(), results_.end(), [](const AssertionResult& r) { return r.passed; });
}

}  // namespace sim
