#pragma once
#include <string>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/sim_time.h"
#include "sim/assertions.h"
#include "sim/world_model.h"

namespace sim {

// The names of the bodies a World built from `world` will have (scene
// bodies, then one per link group of each model: "model/link").
std::vector<std::string> scene_body_names(const WorldModel& world);

// Reads one entry of a scenario's `assertions:` list; body names are checked
// against `bodies` and times against the duration.
Assertion load_assertion(const config::YamlNode& node, const std::vector<std::string>& bodies, drivers::TimeNs duration_ns);

}  // namespace sim
