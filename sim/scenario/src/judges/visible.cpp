// visible / not_visible: at `at` the camera sees at least min_pixels of the body, or none of it.
#include <algorithm>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

class VisibleJudge : public Judge {
 public:
  VisibleJudge(const Assertion& a, const JudgeContext& context) : check_(std::any_cast<const Visible&>(a.check)), line_(a.line), hooks_(context.hooks) {}

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const Visible& v = check_;
    if (poll.now_ns < v.at_ns) return;
    const int pixels = hooks_.visible_pixels ? hooks_.visible_pixels(v.camera, v.body) : -1;
    if (pixels < 0) {
      verdict.fail("no renderer is attached to count pixels");
      return;
    }
    if (hooks_.snapshot) {
      // A model's body is MODEL/LINK: the picture's name must stay a file name.
      std::string body = v.body;
      std::replace(body.begin(), body.end(), '/', '_');
      verdict.attach_snapshot(hooks_.snapshot("visible_" + body + "_" + v.camera + "_line" + std::to_string(line_), v.camera, nullptr));
    }
    const std::string seen = "camera '" + v.camera + "' saw " + std::to_string(pixels) + " pixels of '" + v.body + "'";
    const bool ok = v.visible ? pixels >= v.min_pixels : pixels == 0;
    if (ok) verdict.pass(seen + " at " + text::seconds(poll.now_ns));
    else verdict.fail(seen + (v.visible ? " (at least " + std::to_string(v.min_pixels) + " asked)" : " (none asked)"));
  }

 private:
  const Visible& check_;
  int line_;  // of the assertion, in the snapshot's name
  const SnapshotHooks& hooks_;
};

AssertionCheck load_visible(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"body", "camera", "min_pixels", "at"});
  Visible c;
  c.visible = in.kind == "visible";
  c.body = fields::body_name(n["body"], in.bodies);
  c.camera = n["camera"].string();
  if (c.visible) c.min_pixels = static_cast<int>(n.has("min_pixels") ? n["min_pixels"].integer(1, 100'000'000) : 1);
  else if (n.has("min_pixels")) n["min_pixels"].fail("no min_pixels for not_visible (it means zero pixels)");
  c.at_ns = n.has("at") ? fields::time_of(n["at"], in.duration_ns) : in.duration_ns;
  return c;
}

std::unique_ptr<Judge> make_visible(const Assertion& a, const JudgeContext& context) { return std::make_unique<VisibleJudge>(a, context); }

AssertionFigure figure_of_visible(const AssertionCheck& check) {
  const auto& c = std::any_cast<const Visible&>(check);
  AssertionFigure f;
  f.bodies = {c.body};
  return f;
}

}  // namespace

AssertionKind visible_kind() { return {"visible", load_visible, make_visible, figure_of_visible}; }
AssertionKind not_visible_kind() { return {"not_visible", load_visible, make_visible, figure_of_visible}; }

}  // namespace sim
