// final_pose_in: at the end, base_link is inside a box (world, m).
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class FinalPoseInJudge : public Judge {
 public:
  FinalPoseInJudge(const FinalPoseIn& check, const JudgeContext& context) : check_(check), world_(context.world) {}

  void on_finish(Verdict& verdict) override {
    const FinalPoseIn& r = check_;
    const Eigen::Vector2d xy = world_.robot_state().pose.translation().head<2>();
    const Eigen::AlignedBox2d box(r.min, r.max);
    const std::string region = "[" + fmt(r.min.x()) + ", " + fmt(r.max.x()) + "] x [" + fmt(r.min.y()) + ", " + fmt(r.max.y()) + "]";
    if (box.contains(xy)) verdict.pass("final pose inside " + region);
    else verdict.fail("the final pose is outside " + region);
  }

 private:
  const FinalPoseIn& check_;
  const World& world_;
};

AssertionCheck load_final_pose_in(const AssertionInput& in) {
  FinalPoseIn c;
  fields::box2(in.value, &c.min, &c.max);
  return c;
}

AssertionFigure figure_of_final_pose_in(const AssertionCheck& check) {
  const auto& c = std::any_cast<const FinalPoseIn&>(check);
  AssertionFigure f;
  f.regions.push_back({c.min, {c.max.x(), c.min.y()}, c.max, {c.min.x(), c.max.y()}});
  return f;
}

}  // namespace

AssertionKind final_pose_in_kind() { return {"final_pose_in", load_final_pose_in, make_judge_from<FinalPoseInJudge, FinalPoseIn>, figure_of_final_pose_in}; }

}  // namespace sim
