// progress: base_link's path length reaches min_distance by `within` s. Only
// translation counts: a robot that turns on the spot, creeps in place or
// never moves fails it, whatever else it avoids.
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

struct Progress {
  double min_distance_m = 0.5;  // path length base_link must cover (m)
  drivers::TimeNs within_ns = 0;  // deadline (ns of sim time)
};

class ProgressJudge : public Judge {
 public:
  ProgressJudge(const Progress& check, const JudgeContext&) : check_(check) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const Eigen::Vector2d xy = poll.robot_pose.translation().head<2>();
    if (!started_) anchor_ = xy, started_ = true;
    // Distance is summed in steps of at least kStepM, so a resting body's
    // numerical jitter never adds up to progress.
    const double d = (xy - anchor_).norm();
    if (d >= kStepM) {
      travelled_m_ += d;
      anchor_ = xy;
    }
    if (travelled_m_ >= check_.min_distance_m) {
      verdict.pass("base_link travelled " + fmt(travelled_m_) + " m by " + text::seconds(poll.now_ns));
    } else if (poll.now_ns >= check_.within_ns) {
      verdict.fail(shortfall());
    }
  }
  void on_finish(Verdict& verdict) override { verdict.fail(shortfall()); }

 private:
  static constexpr double kStepM = 0.01;

  std::string shortfall() const {
    return "base_link travelled only " + fmt(travelled_m_) + " m by the deadline (at least " + fmt(check_.min_distance_m) + " m asked)";
  }

  const Progress& check_;
  bool started_ = false;
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();  // where the last counted step ended (world, m)
  double travelled_m_ = 0.0;                           // path length so far (m)
};

AssertionCheck load_progress(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"min_distance", "within"});
  Progress c;
  c.min_distance_m = n["min_distance"].number(0.01, 1e4, "m");
  c.within_ns = n.has("within") ? fields::time_of(n["within"], in.duration_ns) : in.duration_ns;
  return c;
}

}  // namespace

AssertionKind progress_kind() { return {"progress", load_progress, make_judge_from<ProgressJudge, Progress>}; }

}  // namespace sim
