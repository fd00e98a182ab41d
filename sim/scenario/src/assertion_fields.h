#pragma once
// Fields the assertion kinds' loaders share: body names checked against the
// world, points and times in range.
#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/sim_time.h"

namespace sim::fields {

constexpr double kMaxCoord = 1e4;  // m

// A body of the world, by name.
std::string body_name(const config::YamlNode& node, const std::vector<std::string>& bodies);
// One body name or a list of them.
std::vector<std::string> body_list(const config::YamlNode& node, const std::vector<std::string>& bodies);
// [x, y] in the world (m).
Eigen::Vector2d point2(const config::YamlNode& node);
// An axis-aligned box {min: [x, y], max: [x, y]} in the world (m), max
// above and right of min.
void box2(const config::YamlNode& node, Eigen::Vector2d* min, Eigen::Vector2d* max);
// A time in seconds, within the scenario's duration (ns).
drivers::TimeNs time_of(const config::YamlNode& node, drivers::TimeNs duration_ns);
// A mapping with only `keys`, or an empty value ("no_contact:" and "no_contact: {}" alike).
void map_or_empty(const config::YamlNode& node, std::initializer_list<std::string_view> keys);

}  // namespace sim::fields
