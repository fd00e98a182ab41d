#pragma once
#include <functional>
#include <memory>
#include <string>

#include "drivers/base_driver.h"
#include "drivers/pose2d.h"
#include "drivers/sensor_drivers.h"

namespace rosio {

// In-process drivers that pass every message through exactly the
// conversions its ROS message imposes (messages.h: float32 scan fields and
// stereo f/T, yaw as a quaternion, cmd_vel stamped on arrival), over the
// simulator's drivers. A run through them is bit for bit the run with the
// stack in another process over ROS in lockstep (tests/ros), and differs
// from the default in-process run only by those roundings.
class WireDrivers {
 public:
  // `clock` is the simulator's time, for stamping commands on arrival as a
  // ROS base does; any driver may be null (a robot without it).
  WireDrivers(drivers::LaserDriver* laser, drivers::StereoDriver* stereo, drivers::BaseDriver* base, std::function<drivers::TimeNs()> clock);
  ~WireDrivers();
  WireDrivers(const WireDrivers&) = delete;
  WireDrivers& operator=(const WireDrivers&) = delete;

  drivers::LaserDriver* laser();
  drivers::StereoDriver* stereo();
  drivers::BaseDriver* base();

  // The task's inputs over their topics: a desired velocity
  // (geometry_msgs/TwistStamped, exact) and a goal (PoseStamped: its yaw
  // through a quaternion).
  static drivers::VelocityCommand desired(const drivers::VelocityCommand& command);
  static drivers::Pose2D goal(const drivers::Pose2D& goal);

 private:
  class Laser;
  class Stereo;
  class Base;
  std::unique_ptr<Laser> laser_;
  std::unique_ptr<Stereo> stereo_;
  std::unique_ptr<Base> base_;
};

}  // namespace rosio
