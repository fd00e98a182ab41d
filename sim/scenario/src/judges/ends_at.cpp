// ends_at: when the run ends, base_link is within tolerance of a pose
// (world), position and heading. Unlike reaches_goal, a robot that got
// there and left fails; the first arrival is the trial's execution time.
#include "../assertion_fields.h"
#include "../end_pose.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

struct EndsAt {
  drivers::Pose2D pose;           // world (m, rad)
  double tolerance_m = 0.2;       // (m)
  double yaw_tolerance_rad = 3.2; // (rad); the default (no yaw given) accepts any heading
};

class EndsAtJudge : public Judge {
 public:
  EndsAtJudge(const EndsAt& check, const JudgeContext&) : check_(check) {}

  void on_poll(const PollInfo& poll, Verdict&) override { path_.add(poll); }
  void on_finish(Verdict& verdict) override {
    path_.judge(check_.pose, {check_.tolerance_m, check_.yaw_tolerance_rad}, "the pose", verdict);
  }
  bool is_goal() const override { return true; }
  drivers::TimeNs goal_met_ns() const override { return path_.first_arrival_ns(); }

 private:
  const EndsAt& check_;
  EndPosePath path_;
};

AssertionCheck load_ends_at(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"x", "y", "yaw", "tolerance", "yaw_tolerance"});
  EndsAt c;
  c.pose.x_m = n["x"].number(-fields::kMaxCoord, fields::kMaxCoord, "m");
  c.pose.y_m = n["y"].number(-fields::kMaxCoord, fields::kMaxCoord, "m");
  c.pose.yaw_rad = n.number_or("yaw", 0.0, -10.0, 10.0, "rad");
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  if (n.has("yaw_tolerance") && !n.has("yaw")) n["yaw_tolerance"].fail("a 'yaw' for the heading tolerance to apply to");
  c.yaw_tolerance_rad = n.has("yaw") ? n.number_or("yaw_tolerance", 0.5, 0.001, 4.0, "rad") : c.yaw_tolerance_rad;
  return c;
}

AssertionFigure figure_of_ends_at(const AssertionCheck& check) {
  const auto& c = std::any_cast<const EndsAt&>(check);
  AssertionFigure f;
  f.circles.push_back({{c.pose.x_m, c.pose.y_m}, c.tolerance_m, c.yaw_tolerance_rad < 3.14 ? std::optional<double>(c.pose.yaw_rad) : std::nullopt});
  return f;
}

}  // namespace

AssertionKind ends_at_kind() { return {"ends_at", load_ends_at, make_judge_from<EndsAtJudge, EndsAt>, figure_of_ends_at}; }

}  // namespace sim
