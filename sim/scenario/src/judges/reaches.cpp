// reaches: base_link enters a box (world, m) by `by` s. The verdict is decided
// the moment it enters, so what the robot does afterwards, and how long the
// run goes on, cannot change it (unlike final_pose_in under a velocity task).
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

struct Reaches {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // box corners (world, m)
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  drivers::TimeNs by_ns = 0;  // deadline (ns of sim time)
};

class ReachesJudge : public Judge {
 public:
  ReachesJudge(const Reaches& check, const JudgeContext&) : check_(check) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const Eigen::AlignedBox2d box(check_.min, check_.max);
    if (box.contains(Eigen::Vector2d(poll.robot_pose.translation().head<2>()))) {
      verdict.pass("base_link entered " + region() + " at " + text::seconds(poll.now_ns));
    } else if (poll.now_ns >= check_.by_ns) {
      verdict.fail("base_link did not enter " + region() + " by the deadline");
    }
  }

 private:
  std::string region() const {
    return "[" + fmt(check_.min.x()) + ", " + fmt(check_.max.x()) + "] x [" + fmt(check_.min.y()) + ", " + fmt(check_.max.y()) + "]";
  }

  const Reaches& check_;
};

AssertionCheck load_reaches(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"min", "max", "by"});
  Reaches c;
  c.min = fields::point2(n["min"]);
  c.max = fields::point2(n["max"]);
  if ((c.max.array() <= c.min.array()).any()) n["max"].fail("a corner above and right of 'min'");
  c.by_ns = n.has("by") ? fields::time_of(n["by"], in.duration_ns) : in.duration_ns;
  return c;
}

AssertionFigure figure_of_reaches(const AssertionCheck& check) {
  const auto& c = std::any_cast<const Reaches&>(check);
  AssertionFigure f;
  f.regions.push_back({c.min, {c.max.x(), c.min.y()}, c.max, {c.min.x(), c.max.y()}});
  return f;
}

}  // namespace

AssertionKind reaches_kind() { return {"reaches", load_reaches, make_judge_from<ReachesJudge, Reaches>, figure_of_reaches}; }

}  // namespace sim
