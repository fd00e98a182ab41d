#pragma once
#include <deque>
#include <string_view>

#include "config/yaml_node.h"
#include "drivers/base_driver.h"
#include "drivers/sensor_drivers.h"
#include "nav/area_of_interest.h"
#include "nav/reactive_avoidance.h"
#include "perception/virtual_maps.h"

namespace stack {

// The first paper's robot: the nodding laser's virtual maps and the
// reactive behaviours over a desired command (section 5; the state machine
// in nav/reactive_avoidance.h), with the area of interest following the
// speed (section 3.3), or the 2D baseline with the scanner held level.
struct ReactiveStackConfig {
  bool three_d = true;                                    // nodding (3D) or the level scanner (2D)
  perception::VirtualMapsConfig maps;
  nav::ReactiveConfig reactive;
  nav::AoiConfig aoi;
  drivers::TimeNs control_period_ns = 50'000'000;         // 20 Hz behaviours (ns)
  drivers::TimeNs aoi_period_ns = 500'000'000;            // area-of-interest updates (ns)
  drivers::TimeNs latency_ns = 0;                         // compute time charged: a command takes effect this much later (ns)
};
ReactiveStackConfig load_reactive_stack_config(const config::YamlNode& node);

// Robot code: runs on whatever calls tick() with the time (the simulator's
// scheduler, or the robot's main loop), through the driver interfaces only.
class ReactiveStack {
 public:
  ReactiveStack(const ReactiveStackConfig& config, drivers::LaserDriver* laser, drivers::BaseDriver* base);

  void set_desired(const drivers::VelocityCommand& desired) { desired_ = desired; }
  void tick(drivers::TimeNs now_ns);
  // The earliest time at which tick() does something without new sensor
  // data (a control step, an area-of-interest update, a delayed command's
  // release): a driver that wakes the stack only when data arrives (over
  // ROS, in lockstep) wakes it then too, and the run is the same as one
  // ticked every millisecond.
  drivers::TimeNs next_deadline_ns() const;

  // The behaviours' state as a word: driving, turning, backing_off or
  // blocked (a dead end: no direction free).
  std::string_view status() const { return reactive_.status(); }
  // The highest forward speed the behaviours are asked for (m/s): in 3D, so
  // that the robot can stop within the area of interest's look-ahead at
  // `desired_mps` (nav/braking.h); in 2D the level scan looks as far as its
  // range and the desired speed stands.
  double speed_limit_mps(double desired_mps) const;

  const perception::VirtualMaps& maps() const { return maps_; }
  const nav::ReactiveAvoidance& behaviours() const { return reactive_; }
  const drivers::VelocityCommand& last_command() const { return last_; }

 private:
  ReactiveStackConfig config_;
  drivers::LaserDriver* laser_;
  drivers::BaseDriver* base_;
  perception::VirtualMaps maps_;
  nav::ReactiveAvoidance reactive_;
  drivers::VelocityCommand desired_;
  drivers::VelocityCommand last_;
  drivers::TimeNs next_control_ns_ = 0;
  drivers::TimeNs next_aoi_ns_ = 0;
  std::deque<std::pair<drivers::TimeNs, drivers::VelocityCommand>> pending_;  // (release time, command)
};

}  // namespace stack
