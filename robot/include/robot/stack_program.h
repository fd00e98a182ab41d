#pragma once
#include <string>
#include <vector>

#include "config/yaml_node.h"

namespace robot {

struct StackProgramOptions {
  std::string stack;    // a stack file ({reactive: ...} or {viewpoint: ...}) or a scenario whose stack: section is used
  std::string drivers;  // {ros: {...}} or {replay: {bag, record}}; empty: ROS with the defaults
  std::vector<std::string> set;  // PATH=VALUE overrides of the stack file's fields
};

// The stack section of a stack file ({reactive: ...} or {viewpoint: ...}),
// or of a scenario's stack:, after the PATH=VALUE overrides of the file's
// fields; checked to name exactly one stack. Throws config::LoadError.
config::YamlNode load_stack_section(const std::string& file, const std::vector<std::string>& set);

// Runs the stack on its drivers until the other side ends the run. Exit
// codes: 0 the run ended, 2 bad input (file:line), 4 the drivers went
// silent or broke the protocol (the base was commanded to stop), 3 a bug.
int run_stack_program(const StackProgramOptions& options);

}  // namespace robot
