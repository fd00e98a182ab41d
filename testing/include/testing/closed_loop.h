#pragma once
// The simulator in closed loop with robot software, for the integration
// tests: one scheduler on the sim clock whose clients come in the order
// sim::ScenarioRunner registers them, so a test sees what a scenario run
// would see:
//   1. physics: the world steps, then the contacts and the step observers
//      are read (any client ticking at t sees the world stepped to t);
//   2. the simulated sensors (SimSensors::register_clients);
//   3. the stack, added with add_stack, every physics step.
// The stack talks to the sim drivers only: sensors().laser(), .stereo(),
// .base(). The runner itself does not fit these tests: they stop on
// predicates, read the stack mid-run and act on the world between chunks.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "sim/robot_model.h"
#include "sim/scheduler.h"
#include "sim/sensors_config.h"
#include "sim/sim_sensors.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace sim::test {

struct ClosedLoopOptions {
  RobotPlacement start;                      // the robot's pose at t = 0
  SensorsConfig sensors;                     // what the robot carries
  std::uint64_t seed = 1;                    // the run's seed: one random stream per sensor from it
  int threads = 2;                           // ray-casting threads; no result depends on it
  std::set<std::string> floors = {"floor"};  // bodies the robot stands on: touching them is not a contact
};

class ClosedLoop {
 public:
  using StepObserver = std::function<void(const World& world)>;
  using StackTick = std::function<void(drivers::TimeNs now_ns)>;

  // The Pioneer in `model`, its sensors registered behind the physics.
  ClosedLoop(WorldModel model, const ClosedLoopOptions& options);
  explicit ClosedLoop(WorldModel model);  // with the default options
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  // The robot software, ticked every physics step after the sensors, from
  // now on (as a scenario's stack is attached) or from `first_tick_ns`.
  // @throws std::logic_error on a second stack: one client, one order.
  void add_stack(StackTick tick, std::optional<drivers::TimeNs> first_tick_ns = std::nullopt);
  // Called after every physics step, once the contacts are recorded.
  void on_step(StepObserver observer);

  void run_for(double seconds);
  void run_for_ns(drivers::TimeNs duration_ns);
  // Runs until `done` holds, checked every 100 ms of sim time, or until
  // `seconds` have passed; true if it held.
  template <class Done>
  bool run_until(double seconds, Done done) {
    const drivers::TimeNs end = scheduler_.now_ns() + drivers::seconds_to_ns(seconds);
    while (scheduler_.now_ns() < end) {
      scheduler_.run_until(scheduler_.now_ns() + kCheckPeriodNs);
      if (done()) return true;
    }
    return false;
  }

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  SimSensors& sensors() { return *sensors_; }
  drivers::TimeNs now_ns() const { return scheduler_.now_ns(); }
  // Bodies the robot touched at some step, floors left out.
  const std::set<std::string>& touched() const { return touched_; }
  // The robot's true base_link position in the world (m).
  Eigen::Vector3d position() const { return world_->robot_state().pose.translation(); }
  // The robot's true planar pose in the world (m, rad).
  drivers::Pose2D pose() const { return drivers::from_isometry(world_->robot_state().pose); }

  static constexpr drivers::TimeNs kCheckPeriodNs = 100 * drivers::kNsPerMillisecond;

 private:
  void step_physics();

  WorldModel model_;
  RobotModel robot_;
  std::set<std::string> floors_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SimSensors> sensors_;
  Scheduler scheduler_;
  std::set<std::string> touched_;
  std::vector<StepObserver> observers_;
  bool has_stack_ = false;
};

}  // namespace sim::test
