#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "sim/articulation.h"
#include "sim/material.h"
#include "sim/package_resolver.h"

namespace sim {

// Limits of a differential-drive base (Pioneer 3-DX figures by default).
struct DriveModel {
  std::string left_wheel_joint;        // continuous joint of the left wheel
  std::string right_wheel_joint;       // continuous joint of the right wheel
  double wheel_radius_m = 0.0975;      // (m)
  double wheel_separation_m = 0.33;    // between wheel contact points (m)
  double max_linear_mps = 1.2;         // (m/s)
  double max_angular_radps = 5.24;     // (rad/s)
  double max_linear_accel_mps2 = 1.0;  // (m/s^2)
  double max_angular_accel_radps2 = 4.0;  // (rad/s^2)
  // The base controller's watchdog: with no command for this long it
  // brakes to a stop (within the acceleration limits) until the next one,
  // as the Pioneer's does when its host goes quiet. 0: none, the last
  // command holds (sim time, ns).
  std::int64_t command_timeout_ns = 0;
};

// A robot: its URDF, materials for its parts and its drive. Immutable.
struct RobotModel {
  std::string name;
  std::filesystem::path source;
  std::shared_ptr<const Articulation> articulation;
  std::map<std::string, Material> materials;  // referenced by URDF material names
  DriveModel drive;
  int left_wheel = -1;   // joint index
  int right_wheel = -1;  // joint index
};

// Loads a robot YAML file (format in docs/worlds.md) and its URDF.
RobotModel load_robot(const std::filesystem::path& file, const PackageResolver& resolver);

}  // namespace sim
