// never_crosses: the robot's footprint never reaches a segment on the floor,
// at any angle (a descending edge approached obliquely, a doorway's line):
// neither a footprint corner nor a footprint edge may touch it, so a segment
// end poking between two corners counts too.
#include "config/load_error.h"
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "../planar_geometry.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

struct NeverCrosses {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // segment end (world, m)
  Eigen::Vector2d to = Eigen::Vector2d::Zero();    // (world, m)
};

class NeverCrossesJudge : public Judge {
 public:
  NeverCrossesJudge(const Assertion& a, const JudgeContext& context)
      : check_(std::any_cast<const NeverCrosses&>(a.check)), world_(context.world) {
    if (reached()) {
      throw config::LoadError(context.scenario.source.string(), a.line, "never_crosses",
                              "a segment the robot's footprint does not start on");
    }
  }

  void on_poll(const PollInfo&, Verdict& verdict) override {
    if (reached()) verdict.fail("the robot's footprint reached the segment " + segment());
  }
  void on_finish(Verdict& verdict) override { verdict.pass("the robot's footprint never reached the segment " + segment()); }

 private:
  bool reached() const { return planar::polygon_meets_segment(world_.robot_footprint(), check_.from, check_.to); }
  std::string segment() const {
    return "(" + fmt(check_.from.x()) + ", " + fmt(check_.from.y()) + ")-(" + fmt(check_.to.x()) + ", " + fmt(check_.to.y()) + ")";
  }

  const NeverCrosses& check_;
  const World& world_;
};

AssertionCheck load_never_crosses(const AssertionInput& in) {
  in.value.allow_only({"from", "to"});
  NeverCrosses c{fields::point2(in.value["from"]), fields::point2(in.value["to"])};
  if ((c.to - c.from).norm() < 1e-3) in.value["to"].fail("a segment end at least 1 mm from 'from'");
  return c;
}

std::unique_ptr<Judge> make_never_crosses(const Assertion& a, const JudgeContext& context) { return std::make_unique<NeverCrossesJudge>(a, context); }

AssertionFigure figure_of_never_crosses(const AssertionCheck& check) {
  const auto& c = std::any_cast<const NeverCrosses&>(check);
  AssertionFigure f;
  f.segments.push_back({c.from, c.to});
  return f;
}

}  // namespace

AssertionKind never_crosses_kind() { return {"never_crosses", load_never_crosses, make_never_crosses, figure_of_never_crosses}; }

}  // namespace sim
