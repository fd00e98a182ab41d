// moved: a body ends at least min_distance from where it started (a pushed can).
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class MovedJudge : public Judge {
 public:
  MovedJudge(const Moved& check, const JudgeContext& context) : check_(check), world_(context.world) {}

  // Where a body starts is where it is after the events at t = 0 (a can placed in the lane).
  void on_step(const StepInfo&, Verdict&) override {
    if (started_) return;
    start_ = world_.body_state(check_.body).pose.translation();
    started_ = true;
  }
  void on_finish(Verdict& verdict) override {
    const double d = (world_.body_state(check_.body).pose.translation() - start_).head<2>().norm();
    if (d >= check_.min_distance_m) verdict.pass("'" + check_.body + "' moved " + fmt(d) + " m");
    else verdict.fail("'" + check_.body + "' moved only " + fmt(d) + " m (at least " + fmt(check_.min_distance_m) + " m asked)");
  }

 private:
  const Moved& check_;
  const World& world_;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();  // after the first step (world, m)
  bool started_ = false;
};

AssertionCheck load_moved(const AssertionInput& in) {
  in.value.allow_only({"body", "min_distance"});
  return Moved{fields::body_name(in.value["body"], in.bodies), in.value.number_or("min_distance", 0.05, 0.0, 100.0, "m")};
}

AssertionFigure figure_of_moved(const AssertionCheck& check) {
  const auto& c = std::any_cast<const Moved&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind moved_kind() { return {"moved", load_moved, make_judge_from<MovedJudge, Moved>, figure_of_moved}; }

}  // namespace sim
