#pragma once
#include "drivers/odometry.h"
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
};

}  // namespace drivers
