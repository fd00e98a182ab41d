#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/sim_time.h"
#include "sim/assertions.h"
#include "sim/judge.h"

namespace sim {

// What a kind's loader reads.
struct AssertionInput {
  const config::YamlNode& value;           // the node under the kind's key
  const std::string& kind;                 // the key (visible and not_visible share a loader)
  const std::vector<std::string>& bodies;  // the world's body names, for checking references
  drivers::TimeNs duration_ns;             // the scenario's; times must lie within it (ns)
};

// One kind of assertion: its YAML key, how it loads, how it is judged.
// Adding a kind is one file in src/judges/ (its parameters, loader and
// judge) and one row of the table in src/assertion_kinds.cpp.
struct AssertionKind {
  std::string_view name;
  // @throws config::LoadError naming the field and what was expected.
  AssertionCheck (*load)(const AssertionInput& in);
  // @pre assertion.check holds what this kind's load returned. @throws config::LoadError (see Judge).
  std::unique_ptr<Judge> (*make_judge)(const Assertion& assertion, const JudgeContext& context);
  // Its geometry, from its parameters alone (null: none to draw).
  AssertionFigure (*figure)(const AssertionCheck& check) = nullptr;
};

// The figure of `assertion` from its kind's parameters (empty when its kind draws nothing).
AssertionFigure assertion_figure(const Assertion& assertion);

// make_judge for the common case: a judge built from its kind's parameters
// (what load returned) and the context.
template <class JudgeT, class Params>
std::unique_ptr<Judge> make_judge_from(const Assertion& assertion, const JudgeContext& context) {
  return std::make_unique<JudgeT>(std::any_cast<const Params&>(assertion.check), context);
}

// Every kind, in the order messages list them.
const std::vector<AssertionKind>& assertion_kinds();
// The kind whose key is `name`; null when there is none.
const AssertionKind* find_assertion_kind(std::string_view name);
// The kinds' keys, comma-separated, for messages.
std::string assertion_kind_names();

}  // namespace sim
