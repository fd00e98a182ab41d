// never_enters: no corner of the robot's footprint, nor base_link, ever enters a box (world, m).
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class NeverEntersJudge : public Judge {
 public:
  NeverEntersJudge(const NeverEnters& check, const JudgeContext& context) : check_(check), world_(context.world) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const NeverEnters& r = check_;
    const Eigen::AlignedBox2d box(r.min, r.max);
    bool inside = box.contains(Eigen::Vector2d(poll.robot_pose.translation().head<2>()));
    for (const auto& corner : world_.robot_footprint()) inside = inside || box.contains(corner);
    if (inside) {
      verdict.fail("the robot entered [" + fmt(r.min.x()) + ", " + fmt(r.max.x()) + "] x [" + fmt(r.min.y()) + ", " + fmt(r.max.y()) + "]");
    }
  }
  void on_finish(Verdict& verdict) override { verdict.pass("the robot never entered the region"); }

 private:
  const NeverEnters& check_;
  const World& world_;
};

AssertionCheck load_never_enters(const AssertionInput& in) {
  NeverEnters c;
  fields::box2(in.value, &c.min, &c.max);
  return c;
}

}  // namespace

AssertionKind never_enters_kind() { return {"never_enters", load_never_enters, make_judge_from<NeverEntersJudge, NeverEnters>}; }

}  // namespace sim
