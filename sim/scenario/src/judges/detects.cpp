// detects: the stack reports an object whose centroid is within tolerance
// of the body's true centre (in the floor plane) by `by`.
#include <algorithm>
#include <cmath>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

class DetectsJudge : public Judge {
 public:
  DetectsJudge(const Detects& check, const JudgeContext& context) : check_(check), context_(context) {}

  void initialize(Verdict& verdict) override {
    if (context_.probe == nullptr || !context_.probe->reports_objects()) {
      verdict.fail("the stack reports no detected objects (use stack: viewpoint, which detects objects in the fused cloud)");
    }
  }

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    if (!poll.read_reports && poll.now_ns < check_.by_ns) return;
    const Eigen::Vector2d truth = context_.world.body_state(check_.body).pose.translation().head<2>();
    // The stack reports in its odometry frame, which starts at the scenario's start pose.
    for (const auto& o : context_.probe->detected_objects()) {
      closest_m_ = std::min(closest_m_, (drivers::apply(context_.scenario.start, o.head<2>()) - truth).norm());
    }
    if (closest_m_ <= check_.tolerance_m) {
      verdict.pass("detected '" + check_.body + "' " + fmt(closest_m_) + " m from its true centre by " + text::seconds(poll.now_ns));
    } else if (poll.now_ns >= check_.by_ns) {
      verdict.fail(std::isinf(closest_m_) ? "no object was detected by the deadline"
                                          : "by the deadline the closest detection was " + fmt(closest_m_) + " m from '" + check_.body +
                                                "' (tolerance " + fmt(check_.tolerance_m) + " m)");
    }
  }

 private:
  const Detects& check_;
  const JudgeContext& context_;
  double closest_m_ = std::numeric_limits<double>::infinity();  // closest detection so far (m)
};

AssertionCheck load_detects(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"body", "tolerance", "by"});
  Detects c;
  c.body = fields::body_name(n["body"], in.bodies);
  c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
  c.by_ns = n.has("by") ? fields::time_of(n["by"], in.duration_ns) : in.duration_ns;
  return c;
}

AssertionFigure figure_of_detects(const AssertionCheck& check) {
  const auto& c = std::any_cast<const Detects&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind detects_kind() { return {"detects", load_detects, make_judge_from<DetectsJudge, Detects>, figure_of_detects}; }

}  // namespace sim
