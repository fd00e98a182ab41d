#include "sim/assertion_loader.h"

#include "sim/assertion_kinds.h"

namespace sim {

std::vector<std::string> scene_body_names(const WorldModel& world) {
  std::vector<std::string> out;
  for (const auto& b : world.bodies) out.push_back(b.name);
  for (const auto& m : world.models) {
    // One simulated body per group of fixed-joined links, named after the
    // group's root: the root link and each child of a movable joint.
    const Articulation& a = *m.articulation;
    out.push_back(m.name + "/" + a.links.front().name);
    for (const auto& j : a.joints) {
      if (j.type != JointType::kFixed) out.push_back(m.name + "/" + a.links[static_cast<std::size_t>(j.child)].name);
    }
  }
  return out;
}

Assertion load_assertion(const config::YamlNode& node, const std::vector<std::string>& bodies, drivers::TimeNs duration_ns) {
  if (!node.is_map() || node.keys().size() != 1) node.fail("one assertion: a mapping with one key (" + assertion_kind_names() + ")");
  Assertion a;
  a.kind = node.keys().front();
  a.line = node.line();
  const config::YamlNode n = node[a.kind];
  const AssertionKind* kind = find_assertion_kind(a.kind);
  if (kind == nullptr) node.fail("a known assertion (" + assertion_kind_names() + "), got '" + a.kind + "'");
  a.check = kind->load(AssertionInput{n, a.kind, bodies, duration_ns});
  return a;
}

}  // namespace sim
