#pragma once
// The first paper's reactive stack in closed loop with the simulator: sim
// sensors -> perception -> behaviours -> velocity and servo commands -> sim,
// every millisecond in lockstep.
#include <memory>
#include <set>
#include <string>

#include "testing/sensor_scenes.h"
#include "sim/scheduler.h"
#include "sim/sim_sensors.h"
#include "sim/world.h"
#include "stack/reactive_stack.h"

namespace nodsim_test {

struct ReactiveLoop {
  sim::WorldModel model;
  sim::RobotModel robot = sim::test::pioneer();
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimSensors> sensors;
  std::unique_ptr<stack::ReactiveStack> stack;
  sim::Scheduler scheduler;
  std::set<std::string> touched;   // bodies the robot touched (floors excluded)
  std::set<std::string> floors;    // bodies it may stand on
  double min_z = 0.0;              // lowest base height seen (m)

  ReactiveLoop(sim::WorldModel w, const sim::RobotPlacement& start, bool three_d, std::uint64_t seed = 1,
               std::set<std::string> floor_bodies = {"floor"})
      : model(std::move(w)), floors(std::move(floor_bodies)) {
    world = std::make_unique<sim::World>(model, &robot, start);
    sim::SensorsConfig sensors_config;
    sensors_config.stereo_enabled = false;  // the first paper's robot has only the laser
    scheduler.add_periodic("physics", world->step_ns(), world->step_ns(), [this](const sim::Tick&) {
      world->step();
      for (const auto& b : world->robot_contacts()) {
        if (!floors.count(b)) touched.insert(b);
      }
      min_z = std::min(min_z, world->robot_state().pose.translation().z());
    });
    sensors = std::make_unique<sim::SimSensors>(world.get(), sensors_config, seed, 2);
    sensors->register_clients(&scheduler, world->step_ns());
    stack::ReactiveStackConfig config;
    config.three_d = three_d;
    stack = std::make_unique<stack::ReactiveStack>(config, &sensors->laser(), &sensors->base());
    scheduler.add_periodic("stack", world->step_ns(), 0, [this](const sim::Tick& t) { stack->tick(t.now_ns); });
  }

  void go(double v, double w = 0.0) { stack->set_desired({scheduler.now_ns(), "base_link", v, w}); }
  // Runs until `done` holds (checked every 100 ms) or `seconds` pass; true if it held.
  template <class Done>
  bool run_until(double seconds, Done done) {
    const drivers::TimeNs end = scheduler.now_ns() + drivers::seconds_to_ns(seconds);
    while (scheduler.now_ns() < end) {
      scheduler.run_until(scheduler.now_ns() + 100'000'000);
      if (done()) return true;
    }
    return false;
  }
  Eigen::Vector3d position() const { return world->robot_state().pose.translation(); }
};

}  // namespace nodsim_test
