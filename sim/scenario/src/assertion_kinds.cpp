// The table of assertion kinds. A kind is its file in judges/ (its loader
// and its judge) and one row here; the row's place is the kind's place in
// the messages that list the kinds.
#include "sim/assertion_kinds.h"

namespace sim {

AssertionKind no_contact_kind();
AssertionKind touches_kind();
AssertionKind min_clearance_kind();
AssertionKind never_falls_kind();
AssertionKind stops_before_edge_kind();
AssertionKind passes_under_kind();
AssertionKind reaches_goal_kind();
AssertionKind detects_kind();
AssertionKind obstacle_at_kind();
AssertionKind visible_kind();
AssertionKind not_visible_kind();
AssertionKind final_pose_in_kind();
AssertionKind never_enters_kind();
AssertionKind moved_kind();
AssertionKind progress_kind();
AssertionKind never_crosses_kind();
AssertionKind stack_status_kind();
AssertionKind reaches_kind();
AssertionKind ends_at_kind();
AssertionKind ends_at_viewpoint_kind();
AssertionKind targets_kind();
AssertionKind matches_golden_kind();

const std::vector<AssertionKind>& assertion_kinds() {
  static const std::vector<AssertionKind> kinds = {
      no_contact_kind(),   touches_kind(),     min_clearance_kind(), never_falls_kind(), stops_before_edge_kind(),
      passes_under_kind(), reaches_goal_kind(), detects_kind(),      obstacle_at_kind(), visible_kind(),
      not_visible_kind(),  final_pose_in_kind(), never_enters_kind(), moved_kind(),        progress_kind(),
      never_crosses_kind(), stack_status_kind(), reaches_kind(),        ends_at_kind(),      ends_at_viewpoint_kind(),
      targets_kind(),      matches_golden_kind(),
  };
  return kinds;
}

const AssertionKind* find_assertion_kind(std::string_view name) {
  for (const auto& k : assertion_kinds()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

AssertionFigure assertion_figure(const Assertion& assertion) {
  const AssertionKind* kind = find_assertion_kind(assertion.kind);
  if (kind == nullptr || kind->figure == nullptr) return {};
  return kind->figure(assertion.check);
}

std::string assertion_kind_names() {
  std::string out;
  for (const auto& k : assertion_kinds()) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

}  // namespace sim
