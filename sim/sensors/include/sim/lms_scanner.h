#pragma once
#include <Eigen/Geometry>
#include <deque>
#include <string>
#include <vector>

#include "drivers/laser_scan.h"
#include "sim/nodding_servo.h"
#include "sim/random_stream.h"
#include "sim/ray_caster.h"
#include "sim/world.h"

namespace sim {

// A SICK LMS 2xx (first paper, sections 2 and 3.3).
struct LmsConfig {
  std::string link = "laser";                  // URDF link at the mirror centre
  std::string tilt_joint = "laser_tilt_joint";  // revolute joint the servo drives
  double angular_resolution_deg = 1.0;  // 1 (181 beams, 13.32 ms), 0.5 (361, 26.64 ms) or 0.25 (721, 53.28 ms)
  double max_range_m = 8.0;             // 8, 32 or 80 (m); also the no-return reading
  double range_resolution_m = 0.001;    // 0.001 (mm mode) or 0.01 (cm mode)
  double min_range_m = 0.05;            // closer returns read as the minimum (m)
  double range_sigma_m = 0.005;         // Gaussian range noise (m): the LMS 200's 1-sigma statistical error in mm mode
  double range_bias_m = 0.0;            // systematic range offset (m)
  // Dropouts (section 2): the return signal is reflectivity * cos(incidence)^k,
  // k = 1 for diffuse surfaces and round_metal_exponent for polished round
  // profiles. Signals at or above signal_full always return, at or below
  // signal_none never; in between the return probability is linear.
  double signal_full = 0.10;
  double signal_none = 0.02;
  double round_metal_exponent = 8.0;
  ServoConfig servo;

  int beams() const;                      // 181, 361 or 721
  drivers::TimeNs scan_period_ns() const; // 13.32, 26.64 or 53.28 ms
  drivers::TimeNs beam_time_ns(int beam) const;  // offset of a beam within its scan (ns)
};

// The probability that a beam returns, per the dropout model above.
double lms_return_probability(const LmsConfig& config, const Material& material, double cos_incidence);

// The simulated scanner. Driven at every physics step, it casts each beam
// at its own time inside the sweep from the robot's pose and the servo's
// pitch at that time (poses interpolated between physics steps), so motion
// and nodding distort scans as they do on the robot.
class LmsScanner {
 public:
  LmsScanner(const LmsConfig& config, const World& world, RandomStream noise);

  // Casts the beams due in (previous call, world.time_ns()]; `caster` must be
  // synced to `world`. Completed scans queue up for next_scan().
  void update(const World& world, RayCaster& caster);
  bool next_scan(drivers::LaserScan* out);
  void command(const drivers::ServoCommand& command) { servo_.command(command); }
  const NoddingServo& servo() const { return servo_; }
  const LmsConfig& config() const { return config_; }

 private:
  void cast_beam(int beam, drivers::TimeNs t_ns, const Eigen::Isometry3d& base, RayCaster& caster);
  void start_scan(drivers::TimeNs start_ns);

  LmsConfig config_;
  NoddingServo servo_;
  RandomStream noise_;
  Eigen::Isometry3d joint_in_base_;  // the tilt joint's frame at zero pitch, in base_link
  const Joint* joint_ = nullptr;
  drivers::TimeNs last_ns_ = -1;
  Eigen::Isometry3d last_base_ = Eigen::Isometry3d::Identity();
  drivers::LaserScan scan_;  // being filled
  int next_beam_ = 0;
  std::vector<Eigen::Vector3d> beam_directions_;  // per beam, in the laser's frame (cos yaw, sin yaw, 0)
  std::deque<drivers::LaserScan> done_;
};

}  // namespace sim
