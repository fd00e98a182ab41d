#include "judge_text.h"
#include "sim/judge.h"

namespace sim {

std::string Verdict::where() const {
  using text::fmt;
  const Eigen::Isometry3d p = context_->world.robot_state().pose;
  return "robot at (" + fmt(p.translation().x()) + ", " + fmt(p.translation().y()) + ", " + fmt(p.translation().z()) +
         ") m, yaw " + fmt(drivers::yaw_of(p)) + " rad";
}

void Verdict::pass(const std::string& message) {
  if (decided_) return;
  decided_ = true;
  result_->passed = true;
  result_->message = message;
  result_->at_ns = context_->world.time_ns();
}

void Verdict::fail(const std::string& message) {
  if (decided_) return;
  decided_ = true;
  AssertionResult& r = *result_;
  r.passed = false;
  r.at_ns = context_->world.time_ns();
  r.message = message + " at " + text::seconds(r.at_ns) + ", " + where();
  if (context_->hooks.snapshot) {
    r.snapshot = context_->hooks.snapshot("failure_" + r.kind + "_line" + std::to_string(r.line), "top", &r.figure);
    if (!r.snapshot.empty()) r.message += "; snapshot " + r.snapshot;
  }
}

}  // namespace sim
