#pragma once
#include "drivers/odometry.h"
#include "sim/random_stream.h"
#include "sim/world.h"

namespace sim {

// Wheel odometry errors: slip (random, per unit of wheel travel) and drift
// (systematic: each wheel's effective radius off by a fraction), so pose-shift
// estimates are as imperfect as the first paper's section 4.4.2 assumes.
struct OdometryConfig {
  double slip_sigma = 0.02;          // std. dev. of each wheel's travel error, relative to its travel
  // Slip that grows with each wheel's acceleration (a stop-and-go base, as
  // a late-commanded one brakes and starts again: paper 2, sec. 6): the
  // relative error's std. dev. is slip_sigma + slip_per_accel * |a|.
  double slip_per_accel = 0.0;       // (per m/s^2 of wheel acceleration)
  double left_scale_error = 0.004;   // left wheel reads this fraction too far
  double right_scale_error = -0.004; // right wheel reads this fraction too far
  drivers::TimeNs period_ns = 20'000'000;  // 50 Hz publication
};

// Integrates noisy wheel increments from the base's true motion at every
// physics step.
class WheelOdometry {
 public:
  WheelOdometry(const OdometryConfig& config, const World& world, RandomStream noise);

  void update(const World& world);  // call after every physics step
  const drivers::Odometry& reading() const { return reading_; }
  const OdometryConfig& config() const { return config_; }

 private:
  OdometryConfig config_;
  RandomStream noise_;
  double separation_m_;
  drivers::TimeNs last_ns_ = 0;
  double last_left_mps_ = 0.0, last_right_mps_ = 0.0;  // each wheel's speed at the previous update (m/s)
  drivers::Odometry reading_;
};

}  // namespace sim
