// ends_at_viewpoint: when the run ends, base_link is at the viewpoint behind
// a body, as paper 2, sec. 5 defines it: in the frame of the robot's pose
// when it looks, [x_c + d_c + x_0, y_c], facing the frame's origin, with
// x_c, y_c the middle of the object's extent, d_c its depth along x and x_0
// the standoff. The object is the body's TRUE geometry (its collision
// shapes), not what any sensor saw: the assertion is the task's
// specification, not the stack's estimate. The frame is the start pose
// (from: start, an object in view at the start) or the pose the stack
// reports it selected the target at (from: selection, an object found by
// search; the body as it is at the end). Judged at the end like ends_at.
#include <cmath>
#include <optional>

#include "../assertion_fields.h"
#include "../body_extent.h"
#include "../end_pose.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

struct EndsAtViewpoint {
  std::string body;
  double standoff_m = 0.6;        // x_0 (m); the viewpoint stack's default
  double tolerance_m = 0.3;       // (m)
  double yaw_tolerance_rad = 0.5; // (rad)
  bool from_selection = false;    // the frame: false the start pose, true the stack's selection pose
};

// Paper 2, sec. 5's viewpoint behind the body, as seen from `frame` (world).
drivers::Pose2D paper_viewpoint(const World& world, const std::string& body, const drivers::Pose2D& frame, double standoff_m) {
  const Eigen::AlignedBox2d extent = body_extent_in_frame(world, body, frame);
  const Eigen::Vector2d c = extent.center();
  const double depth_m = extent.max().x() - extent.min().x();
  const Eigen::Vector2d goal(c.x() + depth_m + standoff_m, c.y());
  drivers::Pose2D in_world = drivers::compose(frame, {goal.x(), goal.y(), std::atan2(-goal.y(), -goal.x())});
  in_world.yaw_rad = drivers::angle_diff(in_world.yaw_rad, 0.0);  // in [-pi, pi], for the messages
  return in_world;
}

class EndsAtViewpointJudge : public Judge {
 public:
  EndsAtViewpointJudge(const EndsAtViewpoint& check, const JudgeContext& context) : check_(check), context_(context) {}

  void initialize(Verdict& verdict) override {
    if (!check_.from_selection) {
      expected_ = paper_viewpoint(context_.world, check_.body, context_.scenario.start, check_.standoff_m);
      draw_viewpoint(verdict);
    } else if (context_.probe == nullptr || !context_.probe->reports_target()) {
      verdict.fail("the stack reports no target selection for 'from: selection' (use stack: viewpoint)");
    }
  }
  void on_poll(const PollInfo& poll, Verdict&) override {
    path_.add(poll);
    if (!check_.from_selection || !poll.read_reports) return;
    // The odometry frame starts at the scenario's start pose (as detects converts).
    if (const auto at = context_.probe->target_selected_at()) selected_at_ = drivers::compose(context_.scenario.start, *at);
  }
  void on_finish(Verdict& verdict) override {
    if (check_.from_selection) {
      if (!selected_at_) {
        verdict.fail("the stack never reported selecting a target, so there is no viewpoint behind '" + check_.body + "'");
        return;
      }
      expected_ = paper_viewpoint(context_.world, check_.body, *selected_at_, check_.standoff_m);
      draw_viewpoint(verdict);
    }
    const std::string from = check_.from_selection ? "the selection pose (" + text::fmt(selected_at_->x_m) + ", " + text::fmt(selected_at_->y_m) +
                                                         ", yaw " + text::fmt(selected_at_->yaw_rad) + ")"
                                                   : "the start";
    path_.judge(*expected_, {check_.tolerance_m, check_.yaw_tolerance_rad}, "the viewpoint behind '" + check_.body + "' seen from " + from,
                verdict);
  }
  bool is_goal() const override { return true; }
  drivers::TimeNs goal_met_ns() const override { return path_.first_arrival_ns(); }

 private:
  void draw_viewpoint(Verdict& verdict) const {
    verdict.figure().circles.push_back({{expected_->x_m, expected_->y_m}, check_.tolerance_m, expected_->yaw_rad});
  }

  const EndsAtViewpoint& check_;
  const JudgeContext& context_;
  EndPosePath path_;
  std::optional<drivers::Pose2D> expected_;     // world (m, rad); known at the start or at the end
  std::optional<drivers::Pose2D> selected_at_;  // the last selection pose the stack reported (world)
};

AssertionCheck load_ends_at_viewpoint(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"body", "standoff", "tolerance", "yaw_tolerance", "from"});
  EndsAtViewpoint c;
  c.body = fields::body_name(n["body"], in.bodies);
  c.standoff_m = n.number_or("standoff", c.standoff_m, 0.0, 10.0, "m");
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  c.yaw_tolerance_rad = n.number_or("yaw_tolerance", c.yaw_tolerance_rad, 0.001, 4.0, "rad");
  const std::string from = n.string_or("from", "start");
  if (from != "start" && from != "selection") n["from"].fail("start or selection, got '" + from + "'");
  c.from_selection = from == "selection";
  return c;
}

AssertionFigure figure_of_ends_at_viewpoint(const AssertionCheck& check) {
  const auto& c = std::any_cast<const EndsAtViewpoint&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind ends_at_viewpoint_kind() {
  return {"ends_at_viewpoint", load_ends_at_viewpoint, make_judge_from<EndsAtViewpointJudge, EndsAtViewpoint>, figure_of_ends_at_viewpoint};
}

}  // namespace sim
