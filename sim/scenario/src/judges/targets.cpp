// targets: the stack's committed target (paper 2, sec. 5: "the object
// selected") lies within tolerance of the body's true centre (in the floor
// plane) by `by`, and the last target it reported is still that body when
// the run ends: a stack that switches to another object fails.
#include <cmath>
#include <limits>
#include <optional>

#include "../assertion_fields.h"
#include "../body_extent.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

struct Targets {
  std::string body;
  double tolerance_m = 0.1;   // (m)
  drivers::TimeNs by_ns = 0;  // (ns)
};

class TargetsJudge : public Judge {
 public:
  TargetsJudge(const Targets& check, const JudgeContext& context) : check_(check), context_(context) {}

  void initialize(Verdict& verdict) override {
    if (context_.probe == nullptr || !context_.probe->reports_target()) {
      verdict.fail("the stack reports no committed target (use stack: viewpoint)");
    }
  }
  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    if (poll.read_reports || poll.now_ns >= check_.by_ns) read_target(poll.now_ns);
    if (!hit_ && poll.now_ns >= check_.by_ns) {
      verdict.fail(std::isinf(closest_m_) ? "the stack committed to no target by the deadline"
                                          : "by the deadline the committed target came no closer than " + fmt(closest_m_) + " m to '" +
                                                check_.body + "' (tolerance " + fmt(check_.tolerance_m) + " m)");
    }
  }
  void on_finish(Verdict& verdict) override {
    const double d = last_m_.value_or(std::numeric_limits<double>::infinity());
    if (d <= check_.tolerance_m) {
      verdict.pass("targeted '" + check_.body + "' " + fmt(closest_m_) + " m from its true centre at " + text::seconds(hit_ns_) +
                   ", still " + fmt(d) + " m at the end");
    } else {
      verdict.fail("targeted '" + check_.body + "' at " + text::seconds(hit_ns_) + ", but the last target reported was " + fmt(d) +
                   " m from it (another object?)");
    }
  }

 private:
  // The true centre: the middle of the body's extent in the odometry frame's
  // axes (those of the start pose), where the stack's estimate lives.
  void read_target(drivers::TimeNs now_ns) {
    const auto c = context_.probe->committed_target();
    if (!c) return;
    const drivers::Pose2D& start = context_.scenario.start;
    const Eigen::Vector2d truth = drivers::apply(start, body_extent_in_frame(context_.world, check_.body, start).center());
    const double d = (drivers::apply(start, c->head<2>()) - truth).norm();
    last_m_ = d;
    closest_m_ = std::min(closest_m_, d);
    if (!hit_ && d <= check_.tolerance_m) {
      hit_ = true;
      hit_ns_ = now_ns;
    }
  }

  const Targets& check_;
  const JudgeContext& context_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // closest committed target so far (m)
  std::optional<double> last_m_;                                // the last one's distance (m)
  bool hit_ = false;
  drivers::TimeNs hit_ns_ = -1;  // when it first came within tolerance (ns)
};

AssertionCheck load_targets(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"body", "tolerance", "by"});
  Targets c;
  c.body = fields::body_name(n["body"], in.bodies);
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  c.by_ns = n.has("by") ? fields::time_of(n["by"], in.duration_ns) : in.duration_ns;
  return c;
}

AssertionFigure figure_of_targets(const AssertionCheck& check) {
  const auto& c = std::any_cast<const Targets&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind targets_kind() { return {"targets", load_targets, make_judge_from<TargetsJudge, Targets>, figure_of_targets}; }

}  // namespace sim
