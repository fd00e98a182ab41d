#pragma once
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>

#include "drivers/base_driver.h"
#include "drivers/sensor_drivers.h"
#include "sim/ray_caster.h"
#include "sim/scheduler.h"
#include "sim/sensors_config.h"
#include "sim/state_hasher.h"
#include "sim/world.h"

namespace sim {

// The robot's simulated sensors and actuators behind the stack's driver
// interfaces (drivers/): the nodding LMS with its servo, the stereo pair,
// wheel odometry and the base. Each sensor draws from its own random stream
// (stream_seed(run seed, sensor name)); ray casting may use several threads
// and gives the same output for any count. Like a hardware driver's buffers,
// the queues are bounded: a stack that falls behind loses the oldest data.
class SimSensors {
 public:
  SimSensors(World* world, const SensorsConfig& config, std::uint64_t run_seed, int threads);
  ~SimSensors();
  SimSensors(const SimSensors&) = delete;
  SimSensors& operator=(const SimSensors&) = delete;

  // Registers the sensors' clients; call after the physics client so that
  // they see each step's result.
  void register_clients(Scheduler* scheduler, drivers::TimeNs physics_step_ns);

  drivers::LaserDriver& laser();    // throws std::logic_error when the laser is disabled
  drivers::StereoDriver& stereo();  // throws std::logic_error when the stereo pair is disabled
  drivers::BaseDriver& base();

  // FNV-1a over every scan, frame and odometry reading produced so far.
  std::uint64_t output_hash() const { return hasher_.value(); }
  // FNV-1a over every velocity command the base received: its arrival time,
  // linear and angular speed, so that two runs' command sequences compare bit
  // for bit (in-process against over ROS).
  std::uint64_t command_hash() const { return command_hasher_.value(); }
  std::int64_t commands_received() const { return commands_; }
  std::int64_t scans_produced() const { return scans_; }
  std::int64_t dropped() const { return dropped_; }  // unread messages the bounded queues let go
  std::int64_t frames_produced() const { return frames_; }
  const RayCaster& caster() const { return *caster_; }
  const LmsScanner* scanner() const { return lms_.get(); }

 private:
  class Laser;
  class Stereo;
  class Base;
  void on_step();
  void on_stereo();
  void on_odometry();

  World* world_;
  SensorsConfig config_;
  int threads_;
  std::unique_ptr<RayCaster> caster_;
  std::unique_ptr<LmsScanner> lms_;
  std::unique_ptr<StereoCamera> stereo_camera_;
  std::unique_ptr<WheelOdometry> odometry_;
  std::deque<drivers::LaserScan> scans_out_;
  std::deque<drivers::StereoFrame> frames_out_;
  drivers::Odometry published_;
  drivers::OdometryHistory history_;  // the last second of published_, for poses at a message's stamp
  std::unique_ptr<Laser> laser_driver_;
  std::unique_ptr<Stereo> stereo_driver_;
  std::unique_ptr<Base> base_driver_;
  StateHasher hasher_;
  StateHasher command_hasher_;
  std::int64_t commands_ = 0;
  std::int64_t scans_ = 0;
  std::int64_t frames_ = 0;
  std::int64_t dropped_ = 0;
  drivers::TimeNs synced_ns_ = -1;
};

}  // namespace sim
