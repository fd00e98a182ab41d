#include "config/load_error.h"
#include "sim/scenario.h"
#include "config/yaml_node.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

constexpr double kMaxDuration = 24.0 * 3600.0;  // s

drivers::VelocityCommand load_command(const config::YamlNode& node) {
  node.allow_only({"linear", "angular"});
  drivers::VelocityCommand c;
  c.linear_mps = node.number_or("linear", 0.0, -20.0, 20.0, "m/s");
  c.angular_radps = node.number_or("angular", 0.0, -50.0, 50.0, "rad/s");
  return c;
}

ScenarioEvent load_event(const config::YamlNode& node, const Scenario& scenario) {
  node.allow_only({"at", "set_joint", "command"});
  ScenarioEvent event;
  const auto at = node["at"];
  event.at_ns = drivers::seconds_to_ns(at.number(0.0, kMaxDuration, "s"));
  if (node.has("set_joint") == node.has("command")) node.fail("exactly one action: set_joint or command");
  if (const auto j = node.optional("set_joint")) {
    j->allow_only({"model", "joint", "position"});
    SetJointEvent set;
    set.model = (*j)["model"].string();
    set.joint = (*j)["joint"].string();
    const ModelInstance* model = nullptr;
    for (const auto& m : scenario.world->models) model = m.name == set.model ? &m : model;
    if (model == nullptr) (*j)["model"].fail("the name of a model in " + scenario.world->source.string());
    const int index = model->articulation->joint_index(set.joint);
    if (index < 0 || model->articulation->joints[static_cast<std::size_t>(index)].type == JointType::kFixed) {
      (*j)["joint"].fail("a movable joint of model '" + set.model + "'");
    }
    set.position = (*j)["position"].number(-1e4, 1e4, "rad or m");
    event.action = set;
  } else {
    CommandEvent c;
    c.command = load_command(node["command"]);
    c.command.stamp_ns = event.at_ns;
    event.action = c;
  }
  return event;
}

}  // namespace

Scenario load_scenario(const fs::path& file, const PackageResolver& base_resolver) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  root.allow_only({"name", "world", "robot", "package_path", "seed", "duration", "physics_step", "start", "command",
                   "events", "sensors", "stack"});
  Scenario s;
  s.source = file;
  s.name = root["name"].string();
  PackageResolver resolver = base_resolver;
  if (const auto roots = root.optional("package_path")) {
    for (std::size_t i = 0; i < roots->size(); ++i) {
      const auto entry = roots->at(i);
      const fs::path dir = fs::path(entry.string()).is_absolute() ? fs::path(entry.string()) : root.directory() / entry.string();
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) entry.fail("an existing folder, got '" + dir.string() + "'");
      resolver.add_root(dir);
    }
  }
  const auto ref = [&](const char* key) {
    const auto node = root[key];
    return resolver.resolve(node.string(), {file.string(), node.line(), node.path()});
  };
  s.world = std::make_shared<const WorldModel>(load_world(ref("world"), resolver));
  if (root.has("robot")) s.robot = std::make_shared<const RobotModel>(load_robot(ref("robot"), resolver));
  s.seed = static_cast<std::uint64_t>(root["seed"].integer(0, std::numeric_limits<std::int64_t>::max()));
  s.duration_ns = drivers::seconds_to_ns(root["duration"].number(1e-3, kMaxDuration, "s"));
  if (const auto step = root.optional("physics_step")) s.step_ns = drivers::seconds_to_ns(step->number(1e-5, 0.02, "s"));
  if (const auto start = root.optional("start")) {
    start->allow_only({"x", "y", "yaw", "z"});
    s.start.x_m = start->number_or("x", 0.0, -1e4, 1e4, "m");
    s.start.y_m = start->number_or("y", 0.0, -1e4, 1e4, "m");
    s.start.yaw_rad = start->number_or("yaw", 0.0, -10.0, 10.0, "rad");
    s.start_floor_z_m = start->number_or("z", 0.0, -100.0, 100.0, "m");
  }
  if (const auto c = root.optional("command")) s.command = load_command(*c);
  if (const auto sensors = root.optional("sensors")) s.sensors = load_sensors(*sensors);
  s.stack = root.optional("stack");
  if (s.stack && !s.robot) s.stack->fail("no stack without a robot (add 'robot')");
  if (const auto events = root.optional("events")) {
    for (std::size_t i = 0; i < events->size(); ++i) {
      const auto node = events->at(i);
      s.events.push_back(load_event(node, s));
      if (s.events.back().at_ns > s.duration_ns) node["at"].fail("a time within the scenario's duration");
    }
  }
  return s;
}

}  // namespace sim
