#include <algorithm>
#include <set>

#include "config/load_error.h"
#include "config/yaml_node.h"
#include "camera_loader.h"
#include "out_of_world.h"
#include "sim/assertion_loader.h"
#include "sim/scenario.h"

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

const ModelInstance& model_named(const config::YamlNode& node, const WorldModel& world) {
  const std::string name = node.string();
  for (const auto& m : world.models) {
    if (m.name == name) return m;
  }
  node.fail("the name of a model in " + world.source.string() + ", got '" + name + "'");
}

// A body the scenario may move: it must exist and have mass.
std::string movable_body(const config::YamlNode& node, const WorldModel& world) {
  const std::string name = node.string();
  for (const auto& b : world.bodies) {
    if (b.name != name) continue;
    if (b.is_static) node.fail("a body with mass ('" + name + "' is static)");
    return name;
  }
  node.fail("the name of a body with mass in " + world.source.string() + ", got '" + name + "'");
}

ScenarioEvent load_event(const config::YamlNode& node, const Scenario& scenario) {
  node.allow_only({"at", "name", "set_joint", "command", "place", "move"});
  ScenarioEvent event;
  event.name = node.string_or("name", "");
  event.at_ns = drivers::seconds_to_ns(node["at"].number(0.0, kMaxDuration, "s"));
  int actions = 0;
  for (const char* key : {"set_joint", "command", "place", "move"}) actions += node.has(key) ? 1 : 0;
  if (actions != 1) node.fail("exactly one action: set_joint, command, place or move");
  if (const auto j = node.optional("set_joint")) {
    j->allow_only({"model", "joint", "position"});
    SetJointEvent set;
    const ModelInstance& model = model_named((*j)["model"], *scenario.world);
    set.model = model.name;
    set.joint = (*j)["joint"].string();
    const int index = model.articulation->joint_index(set.joint);
    if (index < 0 || model.articulation->joints[static_cast<std::size_t>(index)].type == JointType::kFixed) {
      (*j)["joint"].fail("a movable joint of model '" + set.model + "'");
    }
    set.position = (*j)["position"].number(-1e4, 1e4, "rad or m");
    event.action = set;
  } else if (const auto c = node.optional("command")) {
    CommandEvent ce;
    ce.command = load_command(*c);
    ce.command.stamp_ns = event.at_ns;
    event.action = ce;
  } else if (const auto p = node.optional("place")) {
    p->allow_only({"body", "pose"});
    event.action = PlaceEvent{movable_body((*p)["body"], *scenario.world), (*p)["pose"].pose()};
  } else {
    const auto m = node["move"];
    m.allow_only({"body", "velocity", "duration"});
    MoveEvent move;
    move.body = movable_body(m["body"], *scenario.world);
    const auto v = m["velocity"].numbers(2, -10.0, 10.0, "m/s");
    move.velocity_mps = {v[0], v[1]};
    move.duration_ns = drivers::seconds_to_ns(m["duration"].number(1e-3, kMaxDuration, "s"));
    event.action = move;
  }
  return event;
}

Task load_task(const config::YamlNode& node) {
  node.allow_only({"velocity", "goal", "viewpoint"});
  const std::size_t n = node.keys().size();
  if (n != 1) node.fail("exactly one task: velocity, goal or viewpoint");
  if (const auto v = node.optional("velocity")) return VelocityTask{load_command(*v)};
  if (const auto g = node.optional("goal")) {
    g->allow_only({"x", "y", "yaw"});
    GoalTask goal;
    goal.goal.x_m = (*g)["x"].number(-1e4, 1e4, "m");
    goal.goal.y_m = (*g)["y"].number(-1e4, 1e4, "m");
    goal.goal.yaw_rad = g->number_or("yaw", 0.0, -10.0, 10.0, "rad");
    return goal;
  }
  const auto vp = node["viewpoint"];
  if (vp.is_map()) vp.allow_only({});
  return ViewpointTask{};
}

SnapshotRequest load_snapshot(const config::YamlNode& node, const Scenario& scenario) {
  node.allow_only({"name", "camera", "at", "on"});
  SnapshotRequest r;
  r.name = node["name"].string();
  if (r.name.empty() || r.name.find_first_of("/\\ .") != std::string::npos) {
    node["name"].fail("a file stem without '/', '\\', '.' or spaces");
  }
  r.camera = node["camera"].string();
  r.line = node["camera"].line();
  if (node.has("at") == node.has("on")) node.fail("exactly one of 'at' (s) or 'on' (an event name)");
  if (const auto at = node.optional("at")) {
    r.at_ns = drivers::seconds_to_ns(at->number(0.0, kMaxDuration, "s"));
    if (r.at_ns > scenario.duration_ns) at->fail("a time within the scenario's duration");
  } else {
    r.on_event = node["on"].string();
    const bool known = std::any_of(scenario.events.begin(), scenario.events.end(), [&](const ScenarioEvent& e) { return e.name == r.on_event; });
    if (!known) node["on"].fail("the name of an event of this scenario, got '" + r.on_event + "'");
  }
  return r;
}

// name, family, description.
void load_header(const config::YamlNode& root, Scenario* s) {
  s->name = root["name"].string();
  s->family = root.string_or("family", "");
  if (root.has("family")) {
    const std::set<std::string> families = {"tables", "drawers", "cans", "stairs", "paper", "demo", "viewpoint"};
    if (!families.count(s->family)) root["family"].fail("one of tables, drawers, cans, stairs, paper, demo, viewpoint, got '" + s->family + "'");
  }
  s->description = root.string_or("description", "");
}

// `base` with the file's package_path roots (relative to the file) searched after its own.
PackageResolver resolver_for(const config::YamlNode& root, const PackageResolver& base) {
  PackageResolver resolver = base;
  if (const auto roots = root.optional("package_path")) {
    for (std::size_t i = 0; i < roots->size(); ++i) {
      const auto entry = roots->at(i);
      const fs::path dir = entry.file_path();
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) entry.fail("an existing folder, got '" + dir.string() + "'");
      resolver.add_root(dir);
    }
  }
  return resolver;
}

// The world and robot files the scenario names.
void load_models(const config::YamlNode& root, const fs::path& file, const PackageResolver& resolver,
                 const std::vector<WorldOverride>& world, Scenario* s) {
  // A file that is not there is the scenario's error (its line and field),
  // not the missing file's own.
  const auto ref = [&](const char* key) {
    const auto node = root[key];
    const fs::path path = resolver.resolve(node.string(), {file.string(), node.line(), node.path()});
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      node.fail(std::string("an existing ") + key + " file, got '" + node.string() + "' (" + path.string() + " does not exist)");
    }
    return path;
  };
  s->world = std::make_shared<const WorldModel>(load_world(ref("world"), resolver, world));
  if (root.has("robot")) s->robot = std::make_shared<const RobotModel>(load_robot(ref("robot"), resolver));
}

// seed, duration, physics_step, start, and where the world ends below.
void load_timing_and_start(const config::YamlNode& root, Scenario* s) {
  s->seed = static_cast<std::uint64_t>(root["seed"].integer(0, std::numeric_limits<std::int64_t>::max()));
  s->duration_ns = drivers::seconds_to_ns(root["duration"].number(1e-3, kMaxDuration, "s"));
  if (const auto step = root.optional("physics_step")) s->step_ns = drivers::seconds_to_ns(step->number(1e-5, 0.02, "s"));
  if (const auto start = root.optional("start")) {
    start->allow_only({"x", "y", "yaw", "z"});
    s->start.x_m = start->number_or("x", 0.0, -1e4, 1e4, "m");
    s->start.y_m = start->number_or("y", 0.0, -1e4, 1e4, "m");
    s->start.yaw_rad = start->number_or("yaw", 0.0, -10.0, 10.0, "rad");
    s->start_floor_z_m = start->number_or("z", 0.0, -100.0, 100.0, "m");
  }
  s->lowest_floor_z_m = lowest_floor_z(*s->world, s->start_floor_z_m);
  s->out_of_world_depth_m = root.number_or("out_of_world_depth", s->out_of_world_depth_m, 0.01, 1000.0, "m");
}

// task, sensors, stack: what the robot is asked and what runs it.
void load_robot_software(const config::YamlNode& root, Scenario* s) {
  if (const auto t = root.optional("task")) {
    s->task = load_task(*t);
    if (!std::holds_alternative<VelocityTask>(s->task) && !root.has("stack")) t->fail("a velocity task (goal and viewpoint tasks need a 'stack')");
  }
  if (const auto sensors = root.optional("sensors")) s->sensors = load_sensors(*sensors);
  s->stack = root.optional("stack");
  if (s->stack && !s->robot) s->stack->fail("no stack without a robot (add 'robot')");
}

// Events within the duration, names unique.
void load_events(const config::YamlNode& root, Scenario* s) {
  const auto events = root.optional("events");
  if (!events) return;
  for (std::size_t i = 0; i < events->size(); ++i) {
    const auto node = events->at(i);
    s->events.push_back(load_event(node, *s));
    if (s->events.back().at_ns > s->duration_ns) node["at"].fail("a time within the scenario's duration");
    const std::string& name = s->events.back().name;
    for (std::size_t k = 0; !name.empty() && k + 1 < s->events.size(); ++k) {
      if (s->events[k].name == name) node["name"].fail("a name no other event has ('" + name + "' is taken)");
    }
  }
}

// The bodies listed, or by default every body whose name ends in "floor".
void load_floors(const config::YamlNode& root, const std::vector<std::string>& bodies, Scenario* s) {
  if (const auto floors = root.optional("floors")) {
    for (std::size_t i = 0; i < floors->size(); ++i) {
      const auto f = floors->at(i);
      if (std::find(bodies.begin(), bodies.end(), f.string()) == bodies.end()) f.fail("the name of a body in the world, got '" + f.string() + "'");
      s->floors.push_back(f.string());
    }
  } else {
    for (const auto& b : bodies) {
      if (b.size() >= 5 && b.compare(b.size() - 5, 5, "floor") == 0) s->floors.push_back(b);
    }
  }
}

void load_snapshots(const config::YamlNode& root, Scenario* s) {
  const auto snaps = root.optional("snapshots");
  if (!snaps) return;
  for (std::size_t i = 0; i < snaps->size(); ++i) {
    s->snapshots.push_back(load_snapshot(snaps->at(i), *s));
    for (std::size_t k = 0; k + 1 < s->snapshots.size(); ++k) {
      if (s->snapshots[k].name == s->snapshots.back().name) snaps->at(i)["name"].fail("a name no other snapshot has");
    }
  }
}

// assertions, and end_on_goal, which needs a reaches_goal among them and
// no ends_at kind.
void load_assertions(const config::YamlNode& root, const std::vector<std::string>& bodies, Scenario* s) {
  if (const auto list = root.optional("assertions")) {
    if (!s->robot) list->fail("no assertions without a robot (add 'robot')");
    for (std::size_t i = 0; i < list->size(); ++i) s->assertions.push_back(load_assertion(list->at(i), bodies, s->duration_ns));
  }
  s->end_on_goal = root.boolean_or("end_on_goal", false);
  if (s->end_on_goal && std::none_of(s->assertions.begin(), s->assertions.end(), [](const Assertion& a) {
        return std::any_cast<ReachesGoal>(&a.check) != nullptr;
      })) {
    root["end_on_goal"].fail("a reaches_goal assertion to end on");
  }
  // The ends_at kinds judge where the robot is when the run ends: ending it
  // as the goals first hold would make them hold by construction.
  for (const Assertion& a : s->assertions) {
    if (s->end_on_goal && (a.kind == "ends_at" || a.kind == "ends_at_viewpoint")) {
      root["end_on_goal"].fail("no end_on_goal with '" + a.kind + "' (line " + std::to_string(a.line) +
                               "), which judges the pose at the end of the whole run");
    }
  }
}

void load_trials(const config::YamlNode& root, Scenario* s) {
  const auto trials = root.optional("trials");
  if (!trials) return;
  trials->allow_only({"seeds", "min_success_rate"});
  Trials t;
  const auto seeds = (*trials)["seeds"];
  if (seeds.size() < 1 || seeds.size() > 1000) seeds.fail("a list of 1 to 1000 seeds");
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    t.seeds.push_back(static_cast<std::uint64_t>(seeds.at(i).integer(0, std::numeric_limits<std::int64_t>::max())));
  }
  t.min_success_rate = trials->number_or("min_success_rate", 1.0, 0.0, 1.0, "fraction in [0, 1]");
  if (s->assertions.empty()) trials->fail("assertions to judge each trial by");
  s->trials = t;
}

// The command line's values in place of the file's (`--set PATH=VALUE`, any
// field by the path its errors name), checked as the file's are: a run at
// three times its length, a stack parameter, a start pose, a seed.
std::string override_origin(const ScenarioOverride& o) { return "--set " + o.path + "=" + o.value; }

// world.PATH goes to the world file the scenario names (its `world:` is a
// file reference, not a mapping): the world loader applies it.
bool is_world_override(const ScenarioOverride& o) { return o.path.compare(0, 6, "world.") == 0; }

std::vector<ScenarioOverride> apply_overrides(const config::YamlNode& root, std::vector<ScenarioOverride> overrides) {
  for (auto& o : overrides) {
    const std::string origin = override_origin(o);
    if (is_world_override(o)) {
      o.written = o.path;
      continue;
    }
    o.written = root.set_path(o.path, config::YamlNode::from_text(o.value, origin, o.path), origin);
  }
  return overrides;
}

std::vector<WorldOverride> world_overrides(const std::vector<ScenarioOverride>& overrides) {
  std::vector<WorldOverride> out;
  for (const auto& o : overrides) {
    if (is_world_override(o)) out.push_back({o.path.substr(6), o.value, override_origin(o)});
  }
  return out;
}

// Whether a load error is about what an override wrote: the field it
// replaced or the first one it added (an unknown key, say), or inside it.
// Not an error about a section above it (a stack the robot lacks sensors for).
bool concerns(const config::LoadError& e, const ScenarioOverride& o) { return config::field_within(e.field(), o.written); }

// The sections load in this order, so that a file with several errors
// always reports the same one first.
Scenario load_scenario_tree(const config::YamlNode& root, const fs::path& file, const PackageResolver& base_resolver,
                            const std::vector<WorldOverride>& world) {
  root.allow_only({"name", "family", "description", "world", "robot", "package_path", "seed", "duration", "physics_step",
                   "start", "task", "events", "floors", "sensors", "stack", "cameras", "snapshots", "assertions", "trials", "end_on_goal",
                   "out_of_world_depth"});
  Scenario s;
  s.source = file;
  load_header(root, &s);
  const PackageResolver resolver = resolver_for(root, base_resolver);
  load_models(root, file, resolver, world, &s);
  load_timing_and_start(root, &s);
  load_robot_software(root, &s);
  load_events(root, &s);
  const std::vector<std::string> bodies = scene_body_names(*s.world);
  load_floors(root, bodies, &s);
  s.cameras = load_cameras(root, bodies);
  load_snapshots(root, &s);
  // Assertions may name the robot too, by its robot.yaml name: a picture
  // may show it, or hide it (visible / not_visible).
  std::vector<std::string> assertable = bodies;
  if (s.robot) assertable.push_back(s.robot->name);
  load_assertions(root, assertable, &s);
  load_trials(root, &s);
  return s;
}

}  // namespace

Scenario load_scenario(const fs::path& file, const PackageResolver& base_resolver, const std::vector<ScenarioOverride>& overrides) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  Scenario partial;
  partial.source = file;
  partial.overrides = apply_overrides(root, overrides);
  try {
    Scenario s = load_scenario_tree(root, file, base_resolver, world_overrides(partial.overrides));
    s.overrides = partial.overrides;
    return s;
  } catch (const config::LoadError& e) {
    rethrow_for_overrides(e, partial);
  }
}

void rethrow_for_overrides(const config::LoadError& error, const Scenario& scenario) {
  // The last override of a path is the one in force.
  for (auto it = scenario.overrides.rbegin(); it != scenario.overrides.rend(); ++it) {
    if (concerns(error, *it)) {
      throw config::LoadError(override_origin(*it), 0, error.field(), error.message() + " (scenario " + scenario.source.string() + ")");
    }
  }
  throw error;
}

drivers::VelocityCommand initial_command(const Scenario& scenario) {
  drivers::VelocityCommand c;
  if (const auto* v = std::get_if<VelocityTask>(&scenario.task)) c = v->command;
  c.stamp_ns = 0;
  c.frame = "base_link";
  return c;
}

}  // namespace sim
