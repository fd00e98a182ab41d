#pragma once
#include "drivers/odometry.h"
#include "drivers/odometry_history.h"
#include "drivers/velocity_command.h"

namespace drivers {

// The mobile base as the stack sees it. The simulator implements it over the
// Bullet world; a hardware driver implements it over the robot's serial link.
class BaseDriver {
 public:
  virtual ~BaseDriver() = default;
  // Sets the velocity the base tracks (within its acceleration limits) until
  // the next command.
  virtual void send(const VelocityCommand& command) = 0;
  // The latest odometry reading.
  virtual Odometry odometry() const = 0;
  // The readings of about the last second, oldest first, the latest
  // included: a sensor message's pose at its own stamp is
  // pose_at(odometry_history(), stamp), not the latest reading.
  virtual const OdometryHistory& odometry_history() const = 0;
};

}  // namespace drivers
