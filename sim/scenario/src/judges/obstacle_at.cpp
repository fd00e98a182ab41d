// obstacle_at: the stack's obstacle map holds a point within tolerance of a
// point, or of a body where it is at that moment, by `by`.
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
  ObstacleAtJudge(const ObstacleAt& check, const JudgeContext& context) : check_(check), probe_(context.probe), world_(context.world) {}

  void initialize(Verdict& verdict) override {
    if (probe_ == nullptr || !probe_->reports_obstacles()) {
      verdict.fail("the stack reports no obstacle map (use stack: reactive, whose virtual obstacle map is read)");
    }
  }

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const ObstacleAt& o = check_;
    if (!poll.read_reports && poll.now_ns < o.by_ns) return;
    if (poll.now_ns < o.after_ns) return;
    const Eigen::Vector2d target = o.body.empty() ? o.point : Eigen::Vector2d(world_.body_state(o.body).pose.translation().head<2>());
    // The map's points are in base_link.
    for (const auto& p : probe_->obstacle_points()) closest_m_ = std::min(closest_m_, ((poll.robot_pose * p).head<2>() - target).norm());
    const std::string what = o.body.empty() ? "(" + fmt(o.point.x()) + ", " + fmt(o.point.y()) + ")" : "'" + o.body + "'";
    if (closest_m_ <= o.tolerance_m) {
      verdict.pass("the obstacle map held a point " + fmt(closest_m_) + " m from " + what + " at " + text::seconds(poll.now_ns));
    } else if (poll.now_ns >= o.by_ns) {
      verdict.fail("the obstacle map held no point within " + fmt(o.tolerance_m) + " m of " + what +
                   (o.after_ns > 0 ? " between " + text::seconds(o.after_ns) + " and" : " by") + " the deadline" +
                   (!std::isinf(closest_m_) ? " (closest " + fmt(closest_m_) + " m)" : ""));
    }
  }

 private:
  const ObstacleAt& check_;
  const StackProbe* probe_;
  const World& world_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // closest map point so far (m)
};

AssertionCheck load_obstacle_at(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"x", "y", "body", "tolerance", "after", "by"});
  ObstacleAt c;
  if (n.has("body") == (n.has("x") || n.has("y"))) n.fail("either x and y (a place) or body (a body wherever it is)");
  if (n.has("body")) c.body = fields::body_name(n["body"], in.bodies);
  else c.point = {n["x"].number(-fields::kMaxCoord, fields::kMaxCoord, "m"), n["y"].number(-fields::kMaxCoord, fields::kMaxCoord, "m")};
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  c.by_ns = n.has("by") ? fields::time_of(n["by"], in.duration_ns) : in.duration_ns;
  if (const auto a = n.optional("after")) {
    c.after_ns = fields::time_of(*a, in.duration_ns);
    if (c.after_ns > c.by_ns) a->fail("a time before 'by' (" + std::to_string(drivers::ns_to_seconds(c.by_ns)) + " s)");
  }
  return c;
}

AssertionFigure figure_of_obstacle_at(const AssertionCheck& check) {
  const auto& c = std::any_cast<const ObstacleAt&>(check);
  AssertionFigure f;
  if (c.body.empty()) f.circles.push_back({c.point, c.tolerance_m, std::nullopt});
  else f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind obstacle_at_kind() { return {"obstacle_at", load_obstacle_at, make_judge_from<ObstacleAtJudge, ObstacleAt>, figure_of_obstacle_at}; }

}  // namespace sim
