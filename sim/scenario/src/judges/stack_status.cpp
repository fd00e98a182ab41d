// stack_status: the stack reports a status (blocked, unreachable, reached,
// ...) by `by` s, read through StackProbe::status().
#include <algorithm>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

struct StackStatus {
  std::string is;            // the status word asked for
  drivers::TimeNs by_ns = 0;  // deadline (ns of sim time)
};

class StackStatusJudge : public Judge {
 public:
  StackStatusJudge(const StackStatus& check, const JudgeContext& context) : check_(check), probe_(context.probe) {}

  void initialize(Verdict& verdict) override {
    if (probe_ == nullptr || !probe_->reports_status()) {
      verdict.fail("the stack reports no status (use stack: viewpoint)");
      return;
    }
    const std::vector<std::string> words = probe_->status_words();
    if (!words.empty() && std::find(words.begin(), words.end(), check_.is) == words.end()) {
      verdict.fail("'" + check_.is + "' is no status this stack reports (it reports " + text::quoted(words) + ")");
    }
  }
  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const std::string now = probe_->status();
    if (now != last_) seen_ += (seen_.empty() ? "" : ", ") + ("'" + now + "'"), last_ = now;
    if (now == check_.is) verdict.pass("the stack reported '" + now + "' at " + text::seconds(poll.now_ns));
    else if (poll.now_ns >= check_.by_ns) verdict.fail("the stack never reported '" + check_.is + "' by the deadline (it reported " + seen_ + ")");
  }

 private:
  const StackStatus& check_;
  const StackProbe* probe_;
  std::string last_ = "\n";  // no status read yet
  std::string seen_;         // every status reported, in order
};

AssertionCheck load_stack_status(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"is", "by"});
  StackStatus c;
  c.is = n["is"].string();
  if (c.is.empty()) n["is"].fail("a status word (searching, driving, reached, unreachable, ...)");
  c.by_ns = n.has("by") ? fields::time_of(n["by"], in.duration_ns) : in.duration_ns;
  return c;
}

}  // namespace

AssertionKind stack_status_kind() { return {"stack_status", load_stack_status, make_judge_from<StackStatusJudge, StackStatus>}; }

}  // namespace sim
