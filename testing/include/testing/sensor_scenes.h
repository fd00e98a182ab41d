#pragma once
// Small analytic scenes for the sensor tests, built in code so each test
// shows its geometry.
#include <string>

#include "sim/robot_model.h"
#include "sim/world_model.h"
#include "testing/test_paths.h"

namespace sim::test {

inline Material material(const std::string& name, double reflectivity, bool round_metal = false, bool textureless = false) {
  Material m;
  m.name = name;
  m.reflectivity = reflectivity;
  m.round_metal = round_metal;
  m.textureless = textureless;
  return m;
}

// A floor and the named materials; add bodies with add_box / add_cylinder.
inline WorldModel empty_room() {
  WorldModel w;
  w.name = "analytic";
  w.materials["default"] = Material{"default"};
  w.materials["grey"] = material("grey", 0.5);
  w.materials["black"] = material("black", 0.03);
  w.materials["chrome"] = material("chrome", 0.9, true);
  w.materials["plain_white"] = material("plain_white", 0.8, false, true);
  BodyModel floor;
  floor.name = "floor";
  floor.pose.translation().z() = -0.05;
  floor.shapes.push_back({Eigen::Isometry3d::Identity(), Box{{20, 20, 0.1}}, "grey"});
  w.bodies.push_back(floor);
  return w;
}

inline void add_box(WorldModel* w, const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                    const std::string& material) {
  BodyModel b;
  b.name = name;
  b.pose.translation() = centre;
  b.shapes.push_back({Eigen::Isometry3d::Identity(), Box{size}, material});
  w->bodies.push_back(b);
}

inline void add_cylinder(WorldModel* w, const std::string& name, const Eigen::Vector3d& centre, double radius, double length,
                         const std::string& material, bool dynamic = false) {
  BodyModel b;
  b.name = name;
  b.is_static = !dynamic;
  b.mass_kg = dynamic ? 0.35 : 0.0;
  b.pose.translation() = centre;
  b.shapes.push_back({Eigen::Isometry3d::Identity(), Cylinder{radius, length}, material});
  w->bodies.push_back(b);
}

// The Pioneer without its command watchdog: sensor and closed-loop tests
// often command the base once and watch for longer than the time-out (the
// watchdog's own tests are in sim/world/test/world_test.cpp; scenarios run
// the robot.yaml as it is).
inline RobotModel pioneer() {
  RobotModel robot = load_robot(source_dir() / "robots/pioneer3dx/robot.yaml", repo_resolver());
  robot.drive.command_timeout_ns = 0;
  return robot;
}

}  // namespace sim::test
