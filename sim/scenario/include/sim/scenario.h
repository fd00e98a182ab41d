#pragma once
#include <Eigen/Geometry>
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
#include "config/load_error.h"
#include "config/yaml_node.h"
#include "sim/assertions.h"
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
// Puts a body with mass somewhere else, at rest.
struct PlaceEvent {
  std::string body;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // body frame in the world (m)
};
// Moves a body with mass at a constant planar velocity for a while (a can
// rolled across the robot's path), then lets it go.
struct MoveEvent {
  std::string body;
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  // world axes (m/s)
  drivers::TimeNs duration_ns = 0;                         // (ns)
};
struct ScenarioEvent {
  std::string name;           // optional; snapshots can fire on it
  drivers::TimeNs at_ns = 0;  // sim time the event fires (ns)
  std::variant<SetJointEvent, CommandEvent, PlaceEvent, MoveEvent> action;
};

// What the robot is asked to do. The stack interprets goal and viewpoint
// tasks; without a stack only a velocity task drives the base.
struct VelocityTask {
  drivers::VelocityCommand command;  // constant from t = 0
};
struct GoalTask {
  drivers::Pose2D goal;  // world (m, rad)
};
struct ViewpointTask {};  // look behind the nearest detected object (paper 2, sec. 5)
using Task = std::variant<VelocityTask, GoalTask, ViewpointTask>;

// A picture to take during the run, at a time or when a named event fires.
struct SnapshotRequest {
  std::string name;             // file stem of the PNG
  std::string camera;           // a renderer camera (world, chase, top, stereo_left, stereo_right) or one of `cameras`
  drivers::TimeNs at_ns = -1;   // (ns); -1 when it fires on an event
  std::string on_event;         // event name (empty when timed)
  int line = 0;                 // in the scenario file (1-based)
};

// A camera the scenario defines for its snapshots and `visible` assertions
// (docs/scenarios.md, "Cameras"): a perspective camera at a position looking
// at a point or at a body where it is when the picture is taken, or a view
// straight down over a region.
struct ScenarioCamera {
  std::string name;
  int line = 0;                                 // in the scenario file (1-based)
  std::optional<Eigen::Vector3d> position_m;    // perspective: the eye (world, m)
  std::optional<Eigen::Vector3d> look_at_m;     // looking at this point (world, m) ...
  std::string look_at_body;                     // ... or at this body's centre
  std::optional<Eigen::AlignedBox2d> top_m;     // top view: the region that must show (world, m)
  double hfov_deg = 60.0;                       // perspective (deg)
  int width_px = 640;                           // image size (pixels)
  int height_px = 480;
};

// The same scenario over several seeds, summarised like the second paper's
// Table 3: success rate and execution time of the successful trials.
struct Trials {
  std::vector<std::uint64_t> seeds;
  double min_success_rate = 1.0;  // the scenario passes at or above this fraction
};

// `--set PATH=VALUE`: any field of the scenario by the path its errors name
// (stack.viewpoint.tracker.trim_fraction, start.x, events[2].at, seed).
struct ScenarioOverride {
  std::string path;     // field path
  std::string value;    // YAML text
  std::string written;  // set by load_scenario: the outermost field it added or replaced
};

// What a scenario file describes (format in docs/scenarios.md). Immutable.
struct Scenario {
  std::string name;
  std::filesystem::path source;
  std::vector<ScenarioOverride> overrides;  // applied to the file's values (--set)
  std::shared_ptr<const WorldModel> world;
  std::shared_ptr<const RobotModel> robot;
  drivers::Pose2D start;                // robot start pose in the world (m, rad)
  double start_floor_z_m = 0.0;         // floor height under the start pose (m)
  std::uint64_t seed = 0;               // seeds every random stream of the run
  drivers::TimeNs duration_ns = 0;      // run length (ns)
  drivers::TimeNs step_ns = drivers::kNsPerMillisecond;  // physics step (ns)
  std::string family;                   // CTest label (tables, drawers, cans, stairs, paper, demo, viewpoint)
  std::string description;
  Task task;                            // default: stand still
  std::vector<ScenarioEvent> events;    // in file order
  std::vector<std::string> floors;      // bodies the robot may stand on (not contacts)
  std::vector<ScenarioCamera> cameras;  // the scenario's own, besides the renderer's
  std::vector<SnapshotRequest> snapshots;
  std::vector<Assertion> assertions;
  std::optional<Trials> trials;
  bool end_on_goal = false;             // end the run once every reaches_goal assertion has held
  // Leaving the world: a body more than `out_of_world_depth_m` below the
  // lowest floor (the lowest top of any static shape, or the start floor)
  // has fallen out of it, and the run ends there.
  double lowest_floor_z_m = 0.0;        // (m)
  double out_of_world_depth_m = 1.0;    // (m)
  SensorsConfig sensors;                // the robot's sensors (used when there is a robot)
  // The robot software to run, as written; the simulator does not interpret
  // it (it must not know the stack): whoever runs the scenario does.
  std::optional<config::YamlNode> stack;
};

// A value given in place of the file's (nodsim run --set PATH=VALUE). It is
// applied before the file is read, so it is checked as the file's value
// would be, and what defaults to it follows: deadlines that default to the
// duration end with the new duration.

// Loads a scenario and the world and robot it names. Package roots listed in
// the file's `package_path` (relative to the file) are searched after those
// in `resolver`. @throws config::LoadError naming the file, line and field
// (for an override: the flag, and the paths that can be set).
Scenario load_scenario(const std::filesystem::path& file, const PackageResolver& resolver,
                       const std::vector<ScenarioOverride>& overrides = {});

// The velocity the task asks for at t = 0 (zero for goal and viewpoint tasks).
drivers::VelocityCommand initial_command(const Scenario& scenario);

// A load error about a field the scenario's overrides set (at the field,
// inside it, or an unknown key on the way) rethrown as the flag's, since the
// file's line says nothing about it; any other error as it is. For the
// sections loaded after load_scenario (the stack's configuration).
[[noreturn]] void rethrow_for_overrides(const config::LoadError& error, const Scenario& scenario);

}  // namespace sim
