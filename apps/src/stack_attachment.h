#pragma once
#include <memory>

#include "config/yaml_node.h"
#include "sim/runner.h"
#include "stack/reactive_stack.h"

namespace apps {

// Puts the robot software a scenario's `stack:` names into the loop: the
// stack ticks every millisecond after the sensors and talks to the sim
// drivers only. The stack object lives in `*holder` for the run's length.
// `stack: {reactive: {...}}`: the first paper's reactive stack.
sim::AttachStack attach_stack(const config::YamlNode& node, std::unique_ptr<stack::ReactiveStack>* holder);

}  // namespace apps
