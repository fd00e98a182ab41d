// passes_under: the robot's base_link passes inside a body's footprint (a table: under its top).
#include <algorithm>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

class PassesUnderJudge : public Judge {
 public:
  PassesUnderJudge(const PassesUnder& check, const JudgeContext& context) : check_(check), world_(context.world) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const Eigen::Vector2d xy = poll.robot_pose.translation().head<2>();
    const Eigen::AlignedBox3d b = world_.body_bounds(check_.body);
    const Eigen::AlignedBox2d top(b.min().head<2>(), b.max().head<2>());
    closest_m_ = std::min(closest_m_, top.exteriorDistance(xy));
    if (top.contains(xy)) verdict.pass("base_link passed under '" + check_.body + "' at " + text::seconds(poll.now_ns));
  }
  void on_finish(Verdict& verdict) override {
    verdict.fail("base_link never passed under '" + check_.body + "' (closest " + text::fmt(closest_m_) + " m from its footprint)");
  }

 private:
  const PassesUnder& check_;
  const World& world_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // base_link's closest approach to the footprint (m)
};

AssertionCheck load_passes_under(const AssertionInput& in) {
  in.value.allow_only({"body"});
  return PassesUnder{fields::body_name(in.value["body"], in.bodies)};
}

AssertionFigure figure_of_passes_under(const AssertionCheck& check) {
  const auto& c = std::any_cast<const PassesUnder&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind passes_under_kind() { return {"passes_under", load_passes_under, make_judge_from<PassesUnderJudge, PassesUnder>, figure_of_passes_under}; }

}  // namespace sim
