#include "assertion_fields.h"

#include <algorithm>

namespace sim::fields {
namespace {

constexpr double kMaxTime = 24.0 * 3600.0;  // s

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 40; ++i) out += (i ? ", " : "") + names[i];
  return out;
}

}  // namespace

std::string body_name(const config::YamlNode& node, const std::vector<std::string>& bodies) {
  std::string name = node.string();
  if (std::find(bodies.begin(), bodies.end(), name) == bodies.end()) {
    node.fail("the name of a body in the world (" + joined(bodies) + "), got '" + name + "'");
  }
  return name;
}

std::vector<std::string> body_list(const config::YamlNode& node, const std::vector<std::string>& bodies) {
  std::vector<std::string> out;
  if (node.is_scalar()) {
    out.push_back(body_name(node, bodies));
  } else {
    if (!node.is_sequence()) node.fail("a body name or a list of body names");
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(body_name(node.at(i), bodies));
  }
  return out;
}

Eigen::Vector2d point2(const config::YamlNode& node) {
  const auto v = node.numbers(2, -kMaxCoord, kMaxCoord, "m");
  return {v[0], v[1]};
}

void box2(const config::YamlNode& node, Eigen::Vector2d* min, Eigen::Vector2d* max) {
  node.allow_only({"min", "max"});
  *min = point2(node["min"]);
  *max = point2(node["max"]);
  if ((max->array() <= min->array()).any()) node["max"].fail("a corner above and right of 'min'");
}

drivers::TimeNs time_of(const config::YamlNode& node, drivers::TimeNs duration_ns) {
  const drivers::TimeNs t = drivers::seconds_to_ns(node.number(0.0, kMaxTime, "s"));
  if (t > duration_ns) node.fail("a time within the scenario's duration (" + std::to_string(drivers::ns_to_seconds(duration_ns)) + " s)");
  return t;
}

void map_or_empty(const config::YamlNode& node, std::initializer_list<std::string_view> keys) {
  if (node.is_map()) node.allow_only(keys);
  else if (node.is_scalar() || node.is_sequence()) node.fail("a mapping (or {})");
}

}  // namespace sim::fields
