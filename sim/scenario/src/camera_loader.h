#pragma once
#include <string>
#include <vector>

#include "config/yaml_node.h"
#include "sim/scenario.h"

namespace sim {

// The scenario's `cameras:` list: each {name, position, look_at | look_at_body,
// hfov_deg, size} or {name, top: {min, max}, size}; names unique. Whether a
// name is also one of the renderer's is for whoever knows the renderer.
// @throws config::LoadError naming the field and what was expected.
std::vector<ScenarioCamera> load_cameras(const config::YamlNode& root, const std::vector<std::string>& bodies);

}  // namespace sim
