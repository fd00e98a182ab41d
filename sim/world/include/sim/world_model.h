#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/articulation.h"
#include "sim/geometry.h"
#include "sim/material.h"
#include "sim/package_resolver.h"
#include "config/yaml_node.h"

namespace sim {

// A rigid body of the scene built from primitives or meshes.
struct BodyModel {
  std::string name;
  bool is_static = true;                                   // static bodies never move
  double mass_kg = 0.0;                                    // uniform density over the shapes' volumes
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // body frame in the world at t = 0
  std::vector<Shape> shapes;                               // in the body frame
};

// A URDF model placed in the scene (furniture with drawers and doors).
struct ModelInstance {
  std::string name;
  std::shared_ptr<const Articulation> articulation;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // root link in the world at t = 0
  bool fixed = true;                                       // root link welded to the world
  std::vector<double> initial_positions;                   // per joint (rad or m)
};

// What a world file describes. Immutable after loading: the World built from
// it holds all that changes.
struct WorldModel {
  std::string name;
  std::filesystem::path source;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // (m/s^2)
  std::map<std::string, Material> materials;
  std::vector<BodyModel> bodies;
  std::vector<ModelInstance> models;
};

// Reads a `materials:` mapping (name -> properties) into `out`.
void load_materials(const config::YamlNode& node, std::map<std::string, Material>* out);
// Reads one shape entry ({box|cylinder|sphere|mesh: ..., pose, material}).
Shape load_shape(const config::YamlNode& node, const PackageResolver& resolver,
                 const std::map<std::string, Material>& materials);

// A value in place of the world file's (a scenario's `--set
// world.PATH=VALUE`, issue 14): PATH as the file's fields are named, except
// that an element of bodies or models may be named by its name
// (bodies.can_1.pose.xyz[0], bodies.can_1.shapes[0].cylinder.radius).
struct WorldOverride {
  std::string path;    // below the world file's top level
  std::string value;   // YAML text
  std::string origin;  // what errors name, e.g. "--set world.bodies.can_1.pose.xyz[0]=2"
};

// Loads a world YAML file (format in docs/worlds.md), with `overrides`
// applied before it is read and checked as the file's values are: an error
// about an overridden value names the override's origin, not the file.
WorldModel load_world(const std::filesystem::path& file, const PackageResolver& resolver,
                      const std::vector<WorldOverride>& overrides = {});

}  // namespace sim
