// min_clearance: the robot's collision shapes stay at least a distance from a body's.
#include <algorithm>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class MinClearanceJudge : public Judge {
 public:
  MinClearanceJudge(const MinClearance& check, const JudgeContext& context) : check_(check), world_(context.world) {}

  void on_poll(const PollInfo&, Verdict& verdict) override {
    const double d = world_.robot_clearance(check_.body);
    closest_m_ = std::min(closest_m_, d);
    if (d < check_.distance_m) {
      verdict.fail("the robot came " + fmt(d) + " m from '" + check_.body + "' (at least " + fmt(check_.distance_m) + " m asked)");
    }
  }
  void on_finish(Verdict& verdict) override { verdict.pass("closest approach to '" + check_.body + "' " + fmt(closest_m_) + " m"); }

 private:
  const MinClearance& check_;
  const World& world_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // closest approach so far (m)
};

AssertionCheck load_min_clearance(const AssertionInput& in) {
  in.value.allow_only({"to", "distance"});
  return MinClearance{fields::body_name(in.value["to"], in.bodies), in.value["distance"].number(0.0, 10.0, "m")};
}

AssertionFigure figure_of_min_clearance(const AssertionCheck& check) {
  const auto& c = std::any_cast<const MinClearance&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind min_clearance_kind() { return {"min_clearance", load_min_clearance, make_judge_from<MinClearanceJudge, MinClearance>, figure_of_min_clearance}; }

}  // namespace sim
