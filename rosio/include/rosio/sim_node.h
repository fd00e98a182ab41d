#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "drivers/base_driver.h"
#include "drivers/pose2d.h"
#include "drivers/sensor_drivers.h"
#include "drivers/stack_report.h"
#include "rosio/ros_config.h"

namespace rosio {

// The simulator's side of a run with the stack in another process: the
// simulated drivers' messages go out on standard topics, the stack's
// commands and reports come back (docs/ros.md).
//
// Lockstep: at each instant a scan or a stereo frame reaches the stack
// (what it acts on as it arrives) or the stack's own next deadline (a control
// step, which it announces in each acknowledgement) has come, tick() publishes /clock and a lockstep message with the count of
// messages sent on each topic, then waits for the stack's acknowledgement of
// that instant and every command and report it counts, and hands the
// commands to the simulated drivers before the simulation steps on.
// Odometry and desired velocities go out as they come and are counted in
// the next instant: the stack only stores them until a scan or a deadline.
// Since the stack acts only on sensor data and deadlines, that is the run of
// a stack ticked every millisecond in-process, bit for bit. Without lockstep it publishes
// /clock every tick and takes commands whenever they arrive (a stack on
// use_sim_time, or a real robot's drivers).
class SimNode {
 public:
  struct Drivers {
    drivers::LaserDriver* laser = nullptr;    // null: no laser
    drivers::StereoDriver* stereo = nullptr;  // null: no stereo pair
    drivers::BaseDriver* base = nullptr;      // required
  };
  struct Needs {             // which topics the stack reads, so as to wait for its subscriptions
    bool stereo = false;
    bool desired = false;
  };
  // `truth`: the robot's true pose in the world, published with each
  // odometry reading on the truth topic (evaluation only). `bag`: when not
  // empty, every message published and received is also written there.
  SimNode(const RosConfig& config, Drivers drivers, Needs needs, std::function<drivers::Pose2D()> truth, const std::string& bag);
  ~SimNode();
  SimNode(const SimNode&) = delete;
  SimNode& operator=(const SimNode&) = delete;

  void set_goal(const drivers::Pose2D& goal_odom);            // published (latched) before the first instant
  void set_desired(const drivers::VelocityCommand& desired);  // published at the next tick

  // Throws RosError when the stack does not answer within the time-out.
  void tick(drivers::TimeNs now_ns);
  // Tells the stack the run is over (it exits); closes the bag.
  void finish(drivers::TimeNs now_ns);

  const drivers::StackReport& report() const;  // the stack's latest reports

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rosio
