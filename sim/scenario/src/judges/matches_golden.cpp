// matches_golden: at `at` the camera's picture matches a stored golden PNG.
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

class MatchesGoldenJudge : public Judge {
 public:
  MatchesGoldenJudge(const Assertion& a, const JudgeContext& context)
      : check_(std::any_cast<const MatchesGolden&>(a.check)), line_(a.line), hooks_(context.hooks) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    if (poll.now_ns < check_.at_ns) return;
    if (!hooks_.match_golden) {
      verdict.fail("no renderer is attached to take the picture");
      return;
    }
    const auto outcome = hooks_.match_golden("golden_" + check_.camera + "_line" + std::to_string(line_), check_);
    if (!outcome.snapshot.empty()) verdict.attach_snapshot(outcome.snapshot);
    if (outcome.passed) verdict.pass(outcome.message + " at " + text::seconds(poll.now_ns));
    else verdict.fail(outcome.message);
  }

 private:
  const MatchesGolden& check_;
  int line_;  // of the assertion, in the picture's name
  const SnapshotHooks& hooks_;
};

AssertionCheck load_matches_golden(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"camera", "golden", "tolerance", "max_fraction", "at"});
  MatchesGolden c;
  c.camera = n["camera"].string();
  const std::filesystem::path golden = n["golden"].string();
  if (golden.extension() != ".png") n["golden"].fail("a .png file, got '" + golden.string() + "'");
  c.golden = n["golden"].file_path().lexically_normal().string();
  if (const auto t = n.optional("tolerance")) c.tolerance = static_cast<int>(t->integer(0, 255));
  c.max_fraction = n.number_or("max_fraction", c.max_fraction, 0.0, 1.0, "");
  c.at_ns = n.has("at") ? fields::time_of(n["at"], in.duration_ns) : in.duration_ns;
  return c;
}

std::unique_ptr<Judge> make_matches_golden(const Assertion& a, const JudgeContext& context) {
  return std::make_unique<MatchesGoldenJudge>(a, context);
}

AssertionFigure figure_of_matches_golden(const AssertionCheck&) { return {}; }

}  // namespace

AssertionKind matches_golden_kind() { return {"matches_golden", load_matches_golden, make_matches_golden, figure_of_matches_golden}; }

}  // namespace sim
