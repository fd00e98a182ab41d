#pragma once
#include "sim/lms_scanner.h"
#include "sim/stereo_camera.h"
#include "sim/wheel_odometry.h"
#include "config/yaml_node.h"

namespace sim {

// The robot's sensors as a scenario configures them (docs/scenarios.md).
struct SensorsConfig {
  bool laser_enabled = true;
  LmsConfig laser;
  bool stereo_enabled = true;
  StereoConfig stereo;
  OdometryConfig odometry;
};

// Reads a scenario's `sensors:` mapping; every field optional, validated.
SensorsConfig load_sensors(const config::YamlNode& node);

}  // namespace sim
