#pragma once
#include "drivers/laser_scan.h"
#include "drivers/sim_time.h"

namespace sim {

struct ServoConfig {
  double pitch_min_rad = -0.1745;       // upper bound of the area of interest (-10 deg, looks up)
  double pitch_max_rad = 0.5236;        // lower bound (30 deg, looks down at the floor ahead)
  double rate_rad_per_scan = 0.0349;    // 2 deg per 13.32 ms scan
  drivers::TimeNs scan_period_ns = 13'320'000;  // the period `rate` refers to (ns)
  double encoder_resolution_rad = 0.0015;  // 12-bit encoder over 360 deg
  double limit_rad = 1.0472;            // mechanical limit, both ways (rad)
};

// The servo that nods the scanner (first paper, section 3.3): a triangle wave
// between the area of interest's bounds at a constant pitch rate, exact at any
// sim time. A command changes bounds and rate from the moment it arrives.
class NoddingServo {
 public:
  explicit NoddingServo(const ServoConfig& config);

  // Moves the servo forward to `t_ns` (never backward).
  void advance_to(drivers::TimeNs t_ns);
  void command(const drivers::ServoCommand& command);

  double pitch_rad() const { return pitch_; }
  // What the encoder reports: the pitch quantized to its resolution.
  double encoder_rad() const;
  const ServoConfig& config() const { return config_; }

 private:
  ServoConfig config_;
  drivers::TimeNs now_ns_ = 0;
  double pitch_;
  double direction_ = 1.0;  // +1 toward pitch_max, -1 toward pitch_min
};

}  // namespace sim
