#pragma once
// The simulator and the real perception in lockstep, for the integration
// tests: sim drivers in, virtual maps out. Perception sees only the driver
// interfaces, as on the robot.
#include <memory>

#include "perception/virtual_maps.h"
#include "testing/sensor_scenes.h"
#include "sim/scheduler.h"
#include "sim/sim_sensors.h"
#include "sim/world.h"

namespace nodsim_test {

struct MapsLoop {
  sim::WorldModel model;
  sim::RobotModel robot = sim::test::pioneer();
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::SimSensors> sensors;
  sim::Scheduler scheduler;
  perception::VirtualMaps maps;
  int scans = 0;
  int seen_above_corridor = 0;  // obstacle-class points the corridor left out

  MapsLoop(sim::WorldModel w, const sim::RobotPlacement& start, const sim::SensorsConfig& sensors_config,
           const perception::VirtualMapsConfig& maps_config, std::uint64_t seed = 1)
      : model(std::move(w)), maps(maps_config) {
    world = std::make_unique<sim::World>(model, &robot, start);
    scheduler.add_periodic("physics", world->step_ns(), world->step_ns(), [this](const sim::Tick&) { world->step(); });
    sensors = std::make_unique<sim::SimSensors>(world.get(), sensors_config, seed, 2);
    sensors->register_clients(&scheduler, world->step_ns());
    // The stack: every millisecond, take what the drivers have.
    scheduler.add_periodic("stack", world->step_ns(), 0, [this](const sim::Tick&) {
      drivers::LaserScan scan;
      while (sensors->laser().next_scan(&scan)) {
        maps.update(scan, sensors->base().odometry().pose);
        ++scans;
        for (std::size_t i = 0; i < maps.last_points().size(); ++i) {
          seen_above_corridor += maps.last_classes()[i] == perception::PointClass::kObstacle &&
                                 maps.last_points()[i].p.z() > maps.config().corridor.max_height_m;
        }
      }
    });
  }

  void run_for(double seconds) { scheduler.run_until(scheduler.now_ns() + drivers::seconds_to_ns(seconds)); }
  void drive(double v, double w) { sensors->base().send(drivers::VelocityCommand{scheduler.now_ns(), "base_link", v, w}); }

  // A world point in the robot's current (true) base frame.
  Eigen::Vector3d in_base(const Eigen::Vector3d& world_point) const { return world->robot_state().pose.inverse() * world_point; }
  // Horizontal distance from `p` (base frame) to the map's nearest real point.
  static double nearest(const perception::VirtualMap& map, const Eigen::Vector3d& p) {
    double best = 1e9;
    for (int b = 0; b < map.size(); ++b) {
      const perception::MapPoint& q = map.at(b);
      if (!q.dummy) best = std::min(best, std::hypot(q.x_m - p.x(), q.y_m - p.y()));
    }
    return best;
  }
  // The obstacle (or structure) map's point in the direction of `p` (base frame).
  const perception::MapPoint& toward(const perception::VirtualMap& map, const Eigen::Vector3d& p) const {
    return map.at(map.bin_of(std::atan2(p.y(), p.x())));
  }
};

}  // namespace nodsim_test
