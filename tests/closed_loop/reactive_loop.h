#pragma once
// The first paper's reactive stack in closed loop with the simulator: sim
// sensors -> perception -> behaviours -> velocity and servo commands -> sim,
// every millisecond in lockstep.
#include <algorithm>
#include <memory>
#include <set>
#include <string>

#include "stack/reactive_stack.h"
#include "testing/closed_loop.h"

namespace nodsim_test {

inline sim::test::ClosedLoopOptions reactive_options(const sim::RobotPlacement& start, std::uint64_t seed,
                                                     std::set<std::string> floors) {
  sim::test::ClosedLoopOptions options;
  options.start = start;
  options.sensors.stereo_enabled = false;  // the first paper's robot has only the laser
  options.seed = seed;
  options.floors = std::move(floors);
  return options;
}

struct ReactiveLoop {
  sim::test::ClosedLoop loop;
  std::unique_ptr<stack::ReactiveStack> stack;
  double min_z = 0.0;  // lowest base height seen (m)

  ReactiveLoop(sim::WorldModel w, const sim::RobotPlacement& start, bool three_d, std::uint64_t seed = 1,
               std::set<std::string> floor_bodies = {"floor"})
      : ReactiveLoop(std::move(w), start, config_for(three_d), seed, std::move(floor_bodies)) {}
  ReactiveLoop(sim::WorldModel w, const sim::RobotPlacement& start, const stack::ReactiveStackConfig& config,
               std::uint64_t seed = 1, std::set<std::string> floor_bodies = {"floor"})
      : loop(std::move(w), reactive_options(start, seed, std::move(floor_bodies))) {
    loop.on_step([this](const sim::World& world) { min_z = std::min(min_z, world.robot_state().pose.translation().z()); });
    stack = std::make_unique<stack::ReactiveStack>(config, &loop.sensors().laser(), &loop.sensors().base());
    loop.add_stack([s = stack.get()](drivers::TimeNs now_ns) { s->tick(now_ns); });
  }
  static stack::ReactiveStackConfig config_for(bool three_d) {
    stack::ReactiveStackConfig config;
    config.three_d = three_d;
    return config;
  }

  void go(double v, double w = 0.0) { stack->set_desired({loop.now_ns(), "base_link", v, w}); }
  template <class Done>
  bool run_until(double seconds, Done done) {
    return loop.run_until(seconds, done);
  }
  // Bodies the robot touched (floors excluded).
  const std::set<std::string>& touched() const { return loop.touched(); }
  Eigen::Vector3d position() const { return loop.position(); }
  sim::World& world() { return loop.world(); }
};

}  // namespace nodsim_test
