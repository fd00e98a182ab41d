#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/base_driver.h"
#include "drivers/pose2d.h"
#include "drivers/sensor_drivers.h"
#include "drivers/stack_report.h"
#include "rosio/ros_config.h"

namespace rosio {

// The stack's side of the drivers when it runs as its own program
// (nodsim-stack): its laser, stereo pair and base over ROS topics, or fed
// from a recorded bag. The loop is the same for both:
//   while (auto instant = link.next()) { ...; stack.tick(instant->now_ns); link.done(...); }
class StackLink {
 public:
  struct Needs {
    bool stereo = false;   // subscribe to the stereo topics (the viewpoint stack)
    bool desired = false;  // subscribe to the desired velocity (the reactive stack)
  };
  struct Instant {
    drivers::TimeNs now_ns = 0;
    std::optional<drivers::Pose2D> goal;          // a goal received since the last instant (odom)
    std::vector<drivers::VelocityCommand> desired;  // desired velocities received since, in order
  };

  virtual ~StackLink() = default;
  virtual drivers::LaserDriver& laser() = 0;
  virtual drivers::StereoDriver& stereo() = 0;
  virtual drivers::BaseDriver& base() = 0;

  // Waits for the next instant with every message it counts; none: the run
  // is over. Throws RosError when the other side went silent (after
  // commanding the base to stop) or broke the protocol.
  virtual std::optional<Instant> next() = 0;
  // The stack has ticked at `now_ns`: publishes its reports and acknowledges.
  virtual void done(drivers::TimeNs now_ns, drivers::TimeNs next_deadline_ns, const drivers::StackReport& report) = 0;

  // FNV-1a over (instant, linear, angular) of every velocity command sent,
  // as the simulator hashes the commands its base receives.
  std::uint64_t command_hash() const { return command_hash_; }
  std::int64_t commands() const { return commands_; }

 protected:
  void count_command(drivers::TimeNs t, const drivers::VelocityCommand& c);

 private:
  std::uint64_t command_hash_ = 0xcbf29ce484222325ULL;
  std::int64_t commands_ = 0;
};

// Over ROS topics (config.lockstep: the handshake with `nodsim run --ros`;
// otherwise an instant at each /clock message). Throws RosError without a master.
std::unique_ptr<StackLink> make_ros_link(const RosConfig& config, StackLink::Needs needs);

// From a bag recorded by `nodsim run --ros --record`:
// the inputs at the recorded instants; commands are counted, and written to
// `record` when not empty. Throws MessageError naming the topic when the bag
// holds another type or ends before the run did.
std::unique_ptr<StackLink> make_replay_link(const std::string& bag, const RosConfig& config, const std::string& record);

}  // namespace rosio
