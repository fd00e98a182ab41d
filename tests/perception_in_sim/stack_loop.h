#pragma once
// The simulator and the real perception in lockstep, for the integration
// tests: sim drivers in, virtual maps out. Perception sees only the driver
// interfaces, as on the robot.
#include <cmath>
#include <memory>

#include "perception/virtual_maps.h"
#include "testing/closed_loop.h"
#include "testing/sensor_scenes.h"

namespace nodsim_test {

inline sim::test::ClosedLoopOptions maps_options(const sim::RobotPlacement& start, const sim::SensorsConfig& sensors,
                                                 std::uint64_t seed) {
  sim::test::ClosedLoopOptions options;
  options.start = start;
  options.sensors = sensors;
  options.seed = seed;
  return options;
}

struct MapsLoop {
  sim::test::ClosedLoop loop;
  perception::VirtualMaps maps;
  int scans = 0;
  int seen_above_corridor = 0;  // obstacle-class points the corridor left out
  int zero_shifts = 0;          // updates after the first that saw no pose shift

  MapsLoop(sim::WorldModel w, const sim::RobotPlacement& start, const sim::SensorsConfig& sensors_config,
           const perception::VirtualMapsConfig& maps_config, std::uint64_t seed = 1)
      : loop(std::move(w), maps_options(start, sensors_config, seed)),
        maps(maps_config) {
    // The stack: every millisecond, take what the drivers have.
    loop.add_stack([this](drivers::TimeNs) { take_scans(); });
  }

  void run_for(double seconds) { loop.run_for(seconds); }
  void drive(double v, double w) { loop.sensors().base().send(drivers::VelocityCommand{loop.now_ns(), "base_link", v, w}); }

  const sim::World& world() const { return loop.world(); }
  // A world point in the robot's current (true) base frame.
  Eigen::Vector3d in_base(const Eigen::Vector3d& world_point) const { return world().robot_state().pose.inverse() * world_point; }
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

 private:
  void take_scans() {
    drivers::LaserScan scan;
    sim::SimSensors& sensors = loop.sensors();
    while (sensors.laser().next_scan(&scan)) {
      // As the reactive stack does: the pose at the scan's centre beam.
      maps.update(scan, drivers::pose_at(sensors.base().odometry_history(), drivers::scan_middle_ns(scan)));
      ++scans;
      zero_shifts += maps.updates() > 1 && maps.last_shift().is_zero();
      for (std::size_t i = 0; i < maps.last_points().size(); ++i) {
        seen_above_corridor += maps.last_classes()[i] == perception::PointClass::kObstacle &&
                               maps.last_points()[i].p.z() > maps.config().corridor.max_height_m;
      }
    }
  }
};

}  // namespace nodsim_test
