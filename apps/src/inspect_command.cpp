#include <iomanip>
#include <iostream>
#include <set>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "apps/package_roots.h"
#include "sim/articulation.h"
#include "config/load_error.h"
#include "sim/robot_model.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "sim/world_model.h"
#include "config/yaml_node.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

void print_articulation(const sim::Articulation& a, const std::string& indent) {
  std::cout << indent << "urdf: " << a.source.string() << " (robot '" << a.name << "')\n";
  std::cout << indent << "links: " << a.links.size() << "\n";
  for (const auto& l : a.links) {
    std::cout << indent << "  " << l.name << ": mass " << l.inertial.mass_kg << " kg, " << l.collisions.size()
              << " collision, " << l.visuals.size() << " visual";
    std::set<std::string> kinds;
    for (const auto& c : l.collisions) kinds.insert(sim::geometry_name(c.geometry));
    for (const auto& v : l.visuals) kinds.insert(sim::geometry_name(v.geometry));
    for (const auto& k : kinds) std::cout << " [" << k << "]";
    std::cout << "\n";
  }
  std::cout << indent << "joints: " << a.joints.size() << "\n";
  for (const auto& j : a.joints) {
    std::cout << indent << "  " << j.name << ": " << sim::joint_type_name(j.type) << " "
              << a.links[static_cast<std::size_t>(j.parent)].name << " -> " << a.links[static_cast<std::size_t>(j.child)].name;
    if (j.type == sim::JointType::kRevolute || j.type == sim::JointType::kPrismatic) {
      std::cout << " limits [" << j.lower << ", " << j.upper << "]";
    }
    std::cout << "\n";
  }
  std::set<std::string> meshes;
  for (const auto& l : a.links) {
    for (const auto& v : l.visuals) {
      if (const auto* m = std::get_if<sim::Mesh>(&v.geometry)) meshes.insert(m->mesh->source.string());
    }
    for (const auto& c : l.collisions) {
      if (const auto* m = std::get_if<sim::Mesh>(&c.geometry)) meshes.insert(m->mesh->source.string());
    }
  }
  std::cout << indent << "meshes loaded: " << meshes.size() << "\n";
  for (const auto& m : meshes) std::cout << indent << "  " << m << "\n";
}

void print_world(const sim::WorldModel& w, const sim::RobotModel* robot, const sim::RobotPlacement& start) {
  std::cout << "world: " << w.name << " (" << w.source.string() << ")\n";
  std::cout << "materials: " << w.materials.size() << "\n";
  std::cout << "scene bodies: " << w.bodies.size() << "\n";
  for (const auto& b : w.bodies) {
    std::cout << "  " << b.name << ": " << (b.is_static ? "static" : "dynamic, " + std::to_string(b.mass_kg) + " kg") << ", "
              << b.shapes.size() << " shape(s)\n";
  }
  std::cout << "models: " << w.models.size() << "\n";
  for (const auto& m : w.models) {
    std::cout << "  " << m.name << ": " << (m.fixed ? "fixed" : "free") << "\n";
    print_articulation(*m.articulation, "    ");
  }
  // Building the Bullet world checks what the loaders cannot (e.g. a moving
  // part without mass) and lists the bodies as the simulation has them.
  const sim::World world(w, robot, start);
  std::cout << "simulated bodies: " << world.body_names().size() << "\n";
  for (const auto& name : world.body_names()) std::cout << "  " << name << "\n";
}

void print_robot(const sim::RobotModel& r) {
  std::cout << "robot: " << r.name << " (" << r.source.string() << ")\n";
  print_articulation(*r.articulation, "  ");
  const auto& d = r.drive;
  std::cout << "  drive: wheels " << d.left_wheel_joint << "/" << d.right_wheel_joint << ", radius " << d.wheel_radius_m
            << " m, separation " << d.wheel_separation_m << " m, max " << d.max_linear_mps << " m/s, "
            << d.max_angular_radps << " rad/s\n";
}

enum class Kind { kUrdf, kMesh, kWorld, kRobot, kScenario };

Kind classify(const fs::path& file) {
  std::string ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".urdf" || ext == ".xml") return Kind::kUrdf;
  if (ext == ".stl" || ext == ".dae" || ext == ".obj") return Kind::kMesh;
  if (ext != ".yaml" && ext != ".yml") {
    throw config::LoadError(file.string(), 0, "", "unknown file type (expected .urdf, .yaml, .stl, .dae or .obj)");
  }
  const config::YamlNode root = config::YamlNode::load_file(file);
  if (root.has("world")) return Kind::kScenario;
  if (root.has("urdf")) return Kind::kRobot;
  return Kind::kWorld;
}

}  // namespace

int inspect_command(const InspectOptions& options) {
  const fs::path file(options.file);
  const sim::PackageResolver resolver = make_resolver(options.package_path, file);
  switch (classify(file)) {
    case Kind::kUrdf: print_articulation(*sim::load_urdf(file, resolver), ""); break;
    case Kind::kMesh: {
      const auto mesh = sim::load_mesh(file, {file.string(), 0, ""});
      std::cout << "mesh: " << file.string() << "\n  vertices: " << mesh->vertices.size()
                << "\n  triangles: " << mesh->triangles.size() << "\n  bounds: [" << mesh->min.transpose() << "] to ["
                << mesh->max.transpose() << "] m\n";
      break;
    }
    case Kind::kWorld: print_world(sim::load_world(file, resolver), nullptr, {}); break;
    case Kind::kRobot: print_robot(sim::load_robot(file, resolver)); break;
    case Kind::kScenario: {
      const sim::Scenario s = sim::load_scenario(file, resolver);
      std::cout << "scenario: " << s.name << " (" << s.source.string() << ")\n  seed: " << s.seed
                << "\n  duration: " << drivers::ns_to_seconds(s.duration_ns) << " s\n  physics step: "
                << drivers::ns_to_seconds(s.step_ns) << " s\n  start: x " << s.start.x_m << " m, y " << s.start.y_m
                << " m, yaw " << s.start.yaw_rad << " rad\n  initial command: " << sim::initial_command(s).linear_mps << " m/s, "
                << sim::initial_command(s).angular_radps << " rad/s\n  events: " << s.events.size()
                << "\n  assertions: " << s.assertions.size() << "\n  snapshots: " << s.snapshots.size() << "\n";
      if (s.robot) print_robot(*s.robot);
      print_world(*s.world, s.robot.get(), {s.start, s.start_floor_z_m});
      break;
    }
  }
  return kPassed;
}

}  // namespace apps
