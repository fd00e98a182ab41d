// no_contact: the robot touches none of the bodies (empty: nothing but the floors).
#include <algorithm>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

class NoContactJudge : public Judge {
 public:
  NoContactJudge(const NoContact& check, const JudgeContext& context) : check_(check), floors_(context.scenario.floors) {}

  void on_step(const StepInfo& step, Verdict& verdict) override {
    for (const auto& b : step.contacts) {
      if (contains(floors_, b)) continue;
      if (check_.bodies.empty() || contains(check_.bodies, b)) {
        verdict.figure().bodies = {b};  // the one it touched, of those named
        verdict.fail("the robot touched '" + b + "'");
        break;
      }
    }
  }
  void on_finish(Verdict& verdict) override {
    verdict.pass(check_.bodies.empty() ? "the robot touched nothing but the floor" : "the robot touched none of " + text::quoted(check_.bodies));
  }

 private:
  const NoContact& check_;
  const std::vector<std::string>& floors_;
};

AssertionCheck load_no_contact(const AssertionInput& in) {
  fields::map_or_empty(in.value, {"with"});
  NoContact c;
  if (in.value.is_map() && in.value.has("with")) c.bodies = fields::body_list(in.value["with"], in.bodies);
  return c;
}

AssertionFigure figure_of_no_contact(const AssertionCheck& check) {
  const auto& c = std::any_cast<const NoContact&>(check);
  AssertionFigure f;
  f.bodies = c.bodies;
  return f;
}

}  // namespace

AssertionKind no_contact_kind() { return {"no_contact", load_no_contact, make_judge_from<NoContactJudge, NoContact>, figure_of_no_contact}; }

}  // namespace sim
