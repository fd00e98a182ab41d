// obstacle_at: the stack's obstacle map holds a point within tolerance of a point by `by`.
#include <algorithm>
#include <cmath>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class ObstacleAtJudge : public Judge {
 public:
  ObstacleAtJudge(const ObstacleAt& check, const JudgeContext& context) : check_(check), probe_(context.probe) {}

  void initialize(Verdict& verdict) override {
    if (probe_ == nullptr || !probe_->reports_obstacles()) {
      verdict.fail("the stack reports no obstacle map (use stack: reactive, whose virtual obstacle map is read)");
    }
  }

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const ObstacleAt& o = check_;
    if (!poll.read_reports && poll.now_ns < o.by_ns) return;
    // The map's points are in base_link.
    for (const auto& p : probe_->obstacle_points()) closest_m_ = std::min(closest_m_, ((poll.robot_pose * p).head<2>() - o.point).norm());
    if (closest_m_ <= o.tolerance_m) {
      verdict.pass("the obstacle map held a point " + fmt(closest_m_) + " m from (" + fmt(o.point.x()) + ", " + fmt(o.point.y()) + ") at " +
                   text::seconds(poll.now_ns));
    } else if (poll.now_ns >= o.by_ns) {
      verdict.fail("the obstacle map held no point within " + fmt(o.tolerance_m) + " m of (" + fmt(o.point.x()) + ", " +
                   fmt(o.point.y()) + ") by the deadline" + (!std::isinf(closest_m_) ? " (closest " + fmt(closest_m_) + " m)" : ""));
    }
  }

 private:
  const ObstacleAt& check_;
  const StackProbe* probe_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // closest map point so far (m)
};

AssertionCheck load_obstacle_at(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"x", "y", "tolerance", "by"});
  ObstacleAt c;
  c.point = {n["x"].number(-fields::kMaxCoord, fields::kMaxCoord, "m"), n["y"].number(-fields::kMaxCoord, fields::kMaxCoord, "m")};
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  c.by_ns = n.has("by") ? fields::time_of(n["by"], in.duration_ns) : in.duration_ns;
  return c;
}

AssertionFigure figure_of_obstacle_at(const AssertionCheck& check) {
  const auto& c = std::any_cast<const ObstacleAt&>(check);
  AssertionFigure f;
  f.circles.push_back({c.point, c.tolerance_m, std::nullopt});
  return f;
}

}  // namespace

AssertionKind obstacle_at_kind() { return {"obstacle_at", load_obstacle_at, make_judge_from<ObstacleAtJudge, ObstacleAt>, figure_of_obstacle_at}; }

}  // namespace sim
