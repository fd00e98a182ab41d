// touches: the robot touches at least one of the bodies (documents a known blind spot).
#include <algorithm>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

class TouchesJudge : public Judge {
 public:
  TouchesJudge(const Touches& check, const JudgeContext&) : check_(check) {}

  void on_step(const StepInfo& step, Verdict& verdict) override {
    for (const auto& b : step.contacts) {
      if (std::find(check_.bodies.begin(), check_.bodies.end(), b) != check_.bodies.end()) {
        verdict.pass("the robot touched '" + b + "' at " + text::seconds(step.now_ns) + " (as expected)");
        break;
      }
    }
  }
  void on_finish(Verdict& verdict) override { verdict.fail("the robot never touched any of " + text::quoted(check_.bodies)); }

 private:
  const Touches& check_;
};

AssertionCheck load_touches(const AssertionInput& in) {
  in.value.allow_only({"any_of"});
  return Touches{fields::body_list(in.value["any_of"], in.bodies)};
}

AssertionFigure figure_of_touches(const AssertionCheck& check) {
  const auto& c = std::any_cast<const Touches&>(check);
  AssertionFigure f;
  f.bodies = c.bodies;
  return f;
}

}  // namespace

AssertionKind touches_kind() { return {"touches", load_touches, make_judge_from<TouchesJudge, Touches>, figure_of_touches}; }

}  // namespace sim
