// reaches_goal: base_link comes within tolerance (and yaw_tolerance) of the goal by `within`.
#include <cmath>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class ReachesGoalJudge : public Judge {
 public:
  ReachesGoalJudge(const ReachesGoal& check, const JudgeContext&) : check_(check) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const ReachesGoal& g = check_;
    const double d = (poll.robot_pose.translation().head<2>() - Eigen::Vector2d(g.goal.x_m, g.goal.y_m)).norm();
    const double dyaw = std::fabs(drivers::angle_diff(drivers::yaw_of(poll.robot_pose), g.goal.yaw_rad));
    if (d < closest_m_) {
      closest_m_ = d;
      yaw_error_at_closest_rad_ = dyaw;
    }
    if (d <= g.tolerance_m && dyaw <= g.yaw_tolerance_rad) {
      met_ns_ = poll.now_ns;
      verdict.pass("reached the goal at " + text::seconds(poll.now_ns) + " (" + fmt(d) + " m, " + fmt(dyaw) + " rad off)");
    } else if (poll.now_ns >= g.within_ns) {
      verdict.fail("the goal (" + fmt(g.goal.x_m) + ", " + fmt(g.goal.y_m) + ") was not reached by the deadline (closest " +
                   fmt(closest_m_) + " m with the heading " + fmt(yaw_error_at_closest_rad_) + " rad off; tolerance " +
                   fmt(g.tolerance_m) + " m, " + fmt(g.yaw_tolerance_rad) + " rad)");
    }
  }
  bool is_goal() const override { return true; }
  drivers::TimeNs goal_met_ns() const override { return met_ns_; }

 private:
  const ReachesGoal& check_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // closest approach so far (m)
  double yaw_error_at_closest_rad_ = 0.0;                       // heading error there (rad)
  drivers::TimeNs met_ns_ = -1;  // when it held (ns); -1: not yet
};

AssertionCheck load_reaches_goal(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"x", "y", "yaw", "tolerance", "yaw_tolerance", "within"});
  ReachesGoal c;
  c.goal.x_m = n["x"].number(-fields::kMaxCoord, fields::kMaxCoord, "m");
  c.goal.y_m = n["y"].number(-fields::kMaxCoord, fields::kMaxCoord, "m");
  c.goal.yaw_rad = n.number_or("yaw", 0.0, -10.0, 10.0, "rad");
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  c.yaw_tolerance_rad = n.has("yaw") ? n.number_or("yaw_tolerance", 0.5, 0.001, 4.0, "rad") : c.yaw_tolerance_rad;
  c.within_ns = n.has("within") ? fields::time_of(n["within"], in.duration_ns) : in.duration_ns;
  return c;
}

AssertionFigure figure_of_reaches_goal(const AssertionCheck& check) {
  const auto& c = std::any_cast<const ReachesGoal&>(check);
  AssertionFigure f;
  f.circles.push_back({{c.goal.x_m, c.goal.y_m}, c.tolerance_m, c.yaw_tolerance_rad < 3.14 ? std::optional<double>(c.goal.yaw_rad) : std::nullopt});
  return f;
}

}  // namespace

AssertionKind reaches_goal_kind() { return {"reaches_goal", load_reaches_goal, make_judge_from<ReachesGoalJudge, ReachesGoal>, figure_of_reaches_goal}; }

}  // namespace sim
