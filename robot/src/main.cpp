// nodsim-stack: the robot's software with its drivers chosen by
// configuration (docs/ros.md). Parses the command line only.
#include <CLI/CLI.hpp>

#include "robot/stack_program.h"

int main(int argc, char** argv) {
  CLI::App app{"nodsim-stack: the reactive or viewpoint stack on ROS drivers or a recorded bag"};
  robot::StackProgramOptions options;
  app.add_option("--stack", options.stack, "Stack YAML ({reactive: {...}} or {viewpoint: {...}}), or a scenario: its stack: section")->required();
  app.add_option("--drivers", options.drivers, "Drivers YAML: {ros: {topics, lockstep, timeout_s, ...}} or {replay: {bag: FILE, record: FILE}} (default: ROS topics, lockstep)");
  app.add_option("--set", options.set, "PATH=VALUE in place of the stack file's value (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return robot::run_stack_program(options);
}
