#include "drivers/sim_time.h"
#include "config/load_error.h"
#include "sim/robot_model.h"
#include "sim/world_model.h"
#include "config/yaml_node.h"

namespace sim {

RobotModel load_robot(const std::filesystem::path& file, const PackageResolver& resolver) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  root.allow_only({"name", "urdf", "materials", "drive"});
  RobotModel robot;
  robot.source = file;
  robot.name = root["name"].string();
  const auto uri = root["urdf"];
  robot.articulation = load_urdf(resolver.resolve(uri.string(), {file.string(), uri.line(), uri.path()}), resolver);
  if (const auto m = root.optional("materials")) load_materials(*m, &robot.materials);

  const auto d = root["drive"];
  d.allow_only({"left_wheel_joint", "right_wheel_joint", "wheel_radius", "wheel_separation", "max_linear_speed",
                "max_angular_speed", "max_linear_accel", "max_angular_accel", "command_timeout"});
  DriveModel& drive = robot.drive;
  drive.left_wheel_joint = d["left_wheel_joint"].string();
  drive.right_wheel_joint = d["right_wheel_joint"].string();
  drive.wheel_radius_m = d.number_or("wheel_radius", drive.wheel_radius_m, 0.005, 2.0, "m");
  drive.wheel_separation_m = d.number_or("wheel_separation", drive.wheel_separation_m, 0.01, 10.0, "m");
  drive.max_linear_mps = d.number_or("max_linear_speed", drive.max_linear_mps, 0.01, 20.0, "m/s");
  drive.max_angular_radps = d.number_or("max_angular_speed", drive.max_angular_radps, 0.01, 50.0, "rad/s");
  drive.max_linear_accel_mps2 = d.number_or("max_linear_accel", drive.max_linear_accel_mps2, 0.01, 100.0, "m/s^2");
  drive.max_angular_accel_radps2 =
      d.number_or("max_angular_accel", drive.max_angular_accel_radps2, 0.01, 500.0, "rad/s^2");
  if (const auto t = d.optional("command_timeout")) drive.command_timeout_ns = drivers::seconds_to_ns(t->number(0.0, 3600.0, "s"));
  const auto wheel = [&](const std::string& key, const std::string& name) {
    const int j = robot.articulation->joint_index(name);
    if (j < 0 || robot.articulation->joints[static_cast<std::size_t>(j)].type != JointType::kContinuous) {
      d[key].fail("the name of a continuous joint in " + robot.articulation->source.string() + ", got '" + name + "'");
    }
    return j;
  };
  robot.left_wheel = wheel("left_wheel_joint", drive.left_wheel_joint);
  robot.right_wheel = wheel("right_wheel_joint", drive.right_wheel_joint);
  return robot;
}

}  // namespace sim
