#pragma once
#include <string>

#include "drivers/sim_time.h"

namespace drivers {

// What the stack asks of the base: forward and turning speed (unicycle model).
struct VelocityCommand {
  TimeNs stamp_ns = 0;              // when the command was issued (ns)
  std::string frame = "base_link";  // frame the twist is expressed in
  double linear_mps = 0.0;          // forward speed along base x (m/s)
  double angular_radps = 0.0;       // turn rate about base z, CCW positive (rad/s)
};

}  // namespace drivers
