#pragma once
#include <string>
#include <vector>

namespace robot {

struct StackProgramOptions {
  std::string stack;    // a stack file ({reactive: ...} or {viewpoint: ...}) or a scenario whose stack: section is used
  std::string drivers;  // {ros: {...}} or {replay: {bag, record}}; empty: ROS with the defaults
  std::vector<std::string> set;  // PATH=VALUE overrides of the stack file's fields
};

// Runs the stack on its drivers until the other side ends the run. Exit
// codes: 0 the run ended, 2 bad input (file:line), 4 the drivers went
// silent or broke the protocol (the base was commanded to stop), 3 a bug.
int run_stack_program(const StackProgramOptions& options);

}  // namespace robot
