// never_falls: the robot's base never drops below its start height by more than max_drop.
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

class NeverFallsJudge : public Judge {
 public:
  NeverFallsJudge(const NeverFalls& check, const JudgeContext& context)
      : check_(check), world_(context.world), start_z_m_(context.world.robot_state().pose.translation().z()) {}

  void on_step(const StepInfo&, Verdict& verdict) override {
    const double z = world_.robot_state().pose.translation().z();
    if (z < start_z_m_ - check_.max_drop_m) verdict.fail("the robot fell: its base is " + text::fmt(start_z_m_ - z) + " m below its start height");
  }
  void on_finish(Verdict& verdict) override { verdict.pass("the robot stayed on its floor level"); }

 private:
  const NeverFalls& check_;
  const World& world_;
  double start_z_m_;  // base_link height before the first step (m)
};

AssertionCheck load_never_falls(const AssertionInput& in) {
  fields::map_or_empty(in.value, {"max_drop"});
  NeverFalls c;
  if (in.value.is_map()) c.max_drop_m = in.value.number_or("max_drop", c.max_drop_m, 0.001, 10.0, "m");
  return c;
}

}  // namespace

AssertionKind never_falls_kind() { return {"never_falls", load_never_falls, make_judge_from<NeverFallsJudge, NeverFalls>}; }

}  // namespace sim
