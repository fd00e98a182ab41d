// visible / not_visible: the camera sees at least min_pixels of the body, or
// none of it, at a time, at the robot's first rest, at some moment of a
// window, or throughout one (sim::Visible).
#include <algorithm>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "../rest_watch.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using When = Visible::When;

class VisibleJudge : public Judge {
 public:
  VisibleJudge(const Assertion& a, const JudgeContext& context) : check_(std::any_cast<const Visible&>(a.check)), line_(a.line), hooks_(context.hooks) {
    next_sample_ns_ = check_.from_ns;
  }

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    switch (check_.when) {
      case When::kAt:
        if (poll.now_ns >= check_.at_ns) judge_now(poll.now_ns, verdict);
        break;
      case When::kRest:
        if (rest_.update(poll)) judge_now(poll.now_ns, verdict);
        break;
      case When::kWithin:
      case When::kDuring:
        sample_window(poll.now_ns, verdict);
        break;
    }
  }

  void on_finish(Verdict& verdict) override {
    if (verdict.decided()) return;
    if (check_.when == When::kRest && rest_.since_ns() >= 0) {
      judge_now(rest_.since_ns(), verdict);  // still when the run ended: the rest it would have held
    } else if (check_.when == When::kRest) {
      verdict.fail(rest_.moved() ? "the robot never came to rest after moving (at the end it moved at " + text::fmt(rest_.last_speed_mps()) + " m/s)"
                                 : "the robot never moved, so it never came to rest");
    } else {
      end_window(verdict);  // a window that ends with the run
    }
  }

 private:
  // Pixels of the body in the camera's object-ID pass; -1 without a renderer.
  int count(Verdict& verdict, bool keep_snapshot) {
    const int pixels = hooks_.visible_pixels ? hooks_.visible_pixels(check_.camera, check_.body) : -1;
    if (pixels < 0) verdict.fail("no renderer is attached to count pixels");
    if (pixels >= 0 && keep_snapshot && hooks_.snapshot) {
      // A model's body is MODEL/LINK: the picture's name must stay a file name.
      std::string body = check_.body;
      std::replace(body.begin(), body.end(), '/', '_');
      verdict.attach_snapshot(hooks_.snapshot("visible_" + body + "_" + check_.camera + "_line" + std::to_string(line_), check_.camera, nullptr));
    }
    return pixels;
  }

  bool holds(int pixels) const { return check_.visible ? pixels >= check_.min_pixels : pixels == 0; }

  void judge_now(drivers::TimeNs now_ns, Verdict& verdict) {
    const int pixels = count(verdict, true);
    if (pixels < 0) return;
    const std::string when = check_.when == When::kRest ? " at the robot's first rest (" + text::seconds(rest_.since_ns()) + ")" : " at " + text::seconds(now_ns);
    if (holds(pixels)) verdict.pass(seen_text(pixels) + when);
    else verdict.fail(seen_text(pixels) + when + asked_text());
  }

  // kWithin passes at the first sample that holds; kDuring fails at the first that does not.
  void sample_window(drivers::TimeNs now_ns, Verdict& verdict) {
    if (now_ns < next_sample_ns_) return;
    if (now_ns > check_.until_ns) {
      end_window(verdict);
      return;
    }
    next_sample_ns_ = now_ns + check_.every_ns;
    const bool during = check_.when == When::kDuring;
    // Only the deciding sample keeps its picture: a kDuring failure takes its own.
    const int pixels = count(verdict, !during);
    if (pixels < 0) return;
    ++samples_;
    // kWithin reports its best sample, kDuring its worst.
    const bool track_most = check_.visible != during;
    if (samples_ == 1 || (track_most ? pixels > extreme_ : pixels < extreme_)) extreme_ = pixels, extreme_ns_ = now_ns;
    if (!during && holds(pixels)) verdict.pass(seen_text(pixels) + " at " + text::seconds(now_ns) + ", within " + window_text());
    if (during && !holds(pixels)) verdict.fail(seen_text(pixels) + " at " + text::seconds(now_ns) + ", during " + window_text() + asked_text());
  }

  void end_window(Verdict& verdict) {
    if (check_.when == When::kDuring && samples_ > 0) {
      const std::string bound = check_.visible ? "at least " : "at most ";
      verdict.pass(seen_text(extreme_, bound) + " during " + window_text());
    } else {
      verdict.fail(missed_text());
    }
  }

  // "camera 'C' saw [qualifier]N pixels of 'B'": every verdict's wording.
  std::string seen_text(int pixels, const std::string& qualifier = "") const {
    return "camera '" + check_.camera + "' saw " + qualifier + std::to_string(pixels) + " pixels of '" + check_.body + "'";
  }
  std::string asked_text() const { return check_.visible ? " (at least " + std::to_string(check_.min_pixels) + " asked)" : " (none asked)"; }
  std::string window_text() const {
    return text::seconds(check_.from_ns) + ".." + text::seconds(check_.until_ns) + " (" + std::to_string(samples_) + (samples_ == 1 ? " sample)" : " samples)");
  }
  std::string missed_text() const {
    if (samples_ == 0) return "no sample fell within " + window_text();
    const std::string best = check_.visible ? "most" : "fewest";
    return seen_text(extreme_, "at " + best + " ") + " (at " + text::seconds(extreme_ns_) + ") within " + window_text() + asked_text();
  }

  const Visible& check_;
  int line_;  // of the assertion, in the snapshot's name
  const SnapshotHooks& hooks_;
  RestWatch rest_;                   // kRest
  drivers::TimeNs next_sample_ns_;   // kWithin, kDuring
  int samples_ = 0;
  int extreme_ = 0;                  // kWithin: the best count so far; kDuring: the worst
  drivers::TimeNs extreme_ns_ = 0;
};

// `within` / `during`: [from, until], two times within the duration, from <= until.
void load_window(const config::YamlNode& n, drivers::TimeNs duration_ns, Visible& c) {
  if (!n.is_sequence() || n.size() != 2) n.fail("[from, until]: two times in s");
  c.from_ns = fields::time_of(n.at(0), duration_ns);
  c.until_ns = fields::time_of(n.at(1), duration_ns);
  if (c.until_ns < c.from_ns) n.at(1).fail("a time not before from (" + text::seconds(c.from_ns) + ")");
}

void load_when(const config::YamlNode& n, drivers::TimeNs duration_ns, Visible& c) {
  const int given = n.has("at") + n.has("within") + n.has("during");
  if (given > 1) n.fail("one of at, within and during");
  if (n.has("every") && !n.has("within") && !n.has("during")) n["every"].fail("no every without within or during (it is their sample period)");
  if (n.has("within") || n.has("during")) {
    c.when = n.has("within") ? When::kWithin : When::kDuring;
    load_window(n[n.has("within") ? "within" : "during"], duration_ns, c);
    if (n.has("every")) c.every_ns = drivers::seconds_to_ns(n["every"].number(0.01, 60.0, "s"));
  } else if (n.has("at") && n["at"].is_scalar() && n["at"].string() == "rest") {
    c.when = When::kRest;
  } else {
    c.when = When::kAt;
    c.at_ns = n.has("at") ? fields::time_of(n["at"], duration_ns) : duration_ns;
  }
}

AssertionCheck load_visible(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"body", "camera", "min_pixels", "at", "within", "during", "every"});
  Visible c;
  c.visible = in.kind == "visible";
  c.body = fields::body_name(n["body"], in.bodies);
  c.camera = n["camera"].string();
  if (c.visible) c.min_pixels = static_cast<int>(n.has("min_pixels") ? n["min_pixels"].integer(1, 100'000'000) : 1);
  else if (n.has("min_pixels")) n["min_pixels"].fail("no min_pixels for not_visible (it means zero pixels)");
  load_when(n, in.duration_ns, c);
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
