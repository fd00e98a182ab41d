#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "drivers/velocity_command.h"
#include "config/yaml_node.h"
#include "sim/package_resolver.h"
#include "sim/robot_model.h"
#include "sim/sensors_config.h"
#include "sim/world_model.h"

namespace sim {

// Scripted changes to the world at a sim time.
struct SetJointEvent {
  std::string model;  // ModelInstance name
  std::string joint;  // movable joint of that model
  double position = 0.0;  // target (rad or m)
};
struct CommandEvent {
  drivers::VelocityCommand command;  // replaces the constant command
};
struct ScenarioEvent {
  drivers::TimeNs at_ns = 0;  // sim time the event fires (ns)
  std::variant<SetJointEvent, CommandEvent> action;
};

// What a scenario file describes (format in docs/scenarios.md). Immutable.
struct Scenario {
  std::string name;
  std::filesystem::path source;
  std::shared_ptr<const WorldModel> world;
  std::shared_ptr<const RobotModel> robot;
  drivers::Pose2D start;                // robot start pose in the world (m, rad)
  double start_floor_z_m = 0.0;         // floor height under the start pose (m)
  std::uint64_t seed = 0;               // seeds every random stream of the run
  drivers::TimeNs duration_ns = 0;      // run length (ns)
  drivers::TimeNs step_ns = drivers::kNsPerMillisecond;  // physics step (ns)
  drivers::VelocityCommand command;     // constant command from t = 0
  std::vector<ScenarioEvent> events;    // in file order
  SensorsConfig sensors;                // the robot's sensors (used when there is a robot)
  // The robot software to run, as written; the simulator does not interpret
  // it (it must not know the stack): whoever runs the scenario does.
  std::optional<config::YamlNode> stack;
};

// Loads a scenario and the world and robot it names. Package roots listed in
// the file's `package_path` (relative to the file) are searched after those
// in `resolver`.
Scenario load_scenario(const std::filesystem::path& file, const PackageResolver& resolver);

}  // namespace sim
