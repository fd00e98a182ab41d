// The fused cloud and the object detector (second paper, section 3,
// Algorithms 1 and 2) on what the simulated Pioneer's sensors deliver
// through the driver interfaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>

#include "perception/cloud_fusion.h"
#include "perception/object_detector.h"
#include "sensor_scenes.h"
#include "sim/scheduler.h"
#include "sim/sim_sensors.h"
#include "sim/world.h"

namespace {

constexpr double kCanRadius = 0.033;  // (m)
constexpr double kCanLength = 0.12;   // (m)

// The Pioneer's sensor mounts as the robot stack is configured with them,
// checked here against the URDF the simulator runs.
perception::CameraMount pioneer_camera() { return perception::CameraMount{}; }
perception::LaserMount pioneer_laser() { return perception::LaserMount{}; }

struct SceneRun {
  std::vector<perception::DetectedObject> objects;  // after the last frame
  Eigen::Vector3d can = Eigen::Vector3d::Zero();    // the can's true centre in base_link (m)
  perception::FusionStats stats;                    // of the last cycle
  int cycles = 0;
  std::size_t max_stored = 0;
};

// The robot standing at the origin facing +x, a can in front of it; the
// stack drains the drivers every physics step and runs Algorithm 1 and 2 on
// every stereo frame with the scans that arrived since the previous one.
SceneRun run_can_scene(const Eigen::Vector2d& can_xy, std::uint64_t seed, drivers::TimeNs duration_ns, double leaf = 0.01) {
  sim::WorldModel model = sim::test::empty_room();
  sim::test::add_cylinder(&model, "can", {can_xy.x(), can_xy.y(), kCanLength / 2}, kCanRadius, kCanLength, "grey", true);
  const sim::RobotModel robot = sim::test::pioneer();
  sim::World world(model, &robot, sim::RobotPlacement{});
  sim::Scheduler scheduler;
  scheduler.add_periodic("physics", world.step_ns(), world.step_ns(), [&](const sim::Tick&) { world.step(); });
  sim::SimSensors sensors(&world, sim::SensorsConfig{}, seed, 1);
  sensors.register_clients(&scheduler, world.step_ns());

  perception::CloudFusion fusion(perception::FusionConfig{}, pioneer_camera(), pioneer_laser());
  perception::DetectorConfig detector;
  detector.voxel_leaf_m = leaf;
  std::vector<perception::TimedScan> scans;
  SceneRun run;
  scheduler.add_periodic("stack", world.step_ns(), world.step_ns(), [&](const sim::Tick&) {
    // A scan is read within one physics step of its completion; the base's
    // latest odometry reading stands for the pose at the scan (the robot
    // stands still here).
    drivers::LaserScan scan;
    while (sensors.laser().next_scan(&scan)) scans.push_back({scan, sensors.base().odometry().pose});
    drivers::StereoFrame frame;
    while (sensors.stereo().next_frame(&frame)) {
      const perception::Cloud& cloud = fusion.cycle(frame, scans, sensors.base().odometry().pose);
      scans.clear();
      run.objects = perception::detect_objects(cloud, detector);
      run.stats = fusion.stats();
      run.max_stored = std::max(run.max_stored, fusion.stored_clouds());
      ++run.cycles;
    }
  });
  scheduler.run_until(duration_ns);
  run.can = (world.robot_state().pose.inverse() * world.body_state("can").pose).translation();
  return run;
}

TEST(ObjectsInSim, TheSensorMountsMatchThePioneerUrdf) {
  const sim::WorldModel model = sim::test::empty_room();
  const sim::RobotModel robot = sim::test::pioneer();
  const sim::World world(model, &robot, sim::RobotPlacement{});
  // Optical frame (z forward, x right, y down) in the stereo_left link (x forward).
  Eigen::Isometry3d optical_in_link = Eigen::Isometry3d::Identity();
  optical_in_link.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Isometry3d optical = world.robot_link_in_base("stereo_left") * optical_in_link;
  EXPECT_TRUE(optical.isApprox(pioneer_camera().optical_in_base, 1e-9)) << optical.matrix();
  // Equation (3)'s t_s: the tilt joint's axis, which at zero pitch is the laser link's origin.
  EXPECT_TRUE(world.robot_link_in_base("laser").translation().isApprox(pioneer_laser().translation, 1e-9));
}

TEST(ObjectsInSim, Explore) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (const Eigen::Vector2d& xy : {Eigen::Vector2d(1.3, 0.0), Eigen::Vector2d(1.25, 0.05), Eigen::Vector2d(1.0, 0.0)}) {
     for (const double leaf : {0.0, 0.01, 0.015, 0.02}) {
      const SceneRun run = run_can_scene(xy, seed, 1500 * drivers::kNsPerMillisecond, leaf);
      if (run.objects.empty()) { std::printf("seed %d xy %.3f %.3f: none\n", (int)seed, xy.x(), xy.y()); continue; }
      const auto& o = run.objects.front();
      const Eigen::Vector3d lo = run.can - Eigen::Vector3d(kCanRadius, kCanRadius, kCanLength / 2);
      const Eigen::Vector3d hi = run.can + Eigen::Vector3d(kCanRadius, kCanRadius, kCanLength / 2);
      const Eigen::Vector3d ec = o.centroid - run.can;
      const Eigen::Vector3d el = o.min - lo;
      const Eigen::Vector3d eh = o.max - hi;
      std::printf("leaf %.3f seed %d xy %.3f %.3f: n=%zu cyl=%d sil=%d r=%.4f  dc=(%+.4f %+.4f %+.4f) dmin=(%+.4f %+.4f %+.4f) dmax=(%+.4f %+.4f %+.4f) %s\n",
                  leaf, (int)seed, xy.x(), xy.y(), o.points, o.cylinder_fit, o.radius_from_silhouette, o.radius_m, ec.x(), ec.y(), ec.z(), el.x(), el.y(), el.z(), eh.x(), eh.y(), eh.z(),
                  (ec.cwiseAbs().maxCoeff() < 0.02 && el.cwiseAbs().maxCoeff() < 0.02 && eh.cwiseAbs().maxCoeff() < 0.02) ? "ok" : "FAIL");
     }
    }
  }
}

TEST(ObjectsInSim, Columns) {
  sim::WorldModel model = sim::test::empty_room();
  sim::test::add_cylinder(&model, "can", {1.3, 0.0, kCanLength / 2}, kCanRadius, kCanLength, "grey", true);
  const sim::RobotModel robot = sim::test::pioneer();
  sim::World world(model, &robot, sim::RobotPlacement{});
  sim::Scheduler scheduler;
  scheduler.add_periodic("physics", world.step_ns(), world.step_ns(), [&](const sim::Tick&) { world.step(); });
  sim::SimSensors sensors(&world, sim::SensorsConfig{}, 7, 1);
  sensors.register_clients(&scheduler, world.step_ns());
  perception::CloudFusion fusion(perception::FusionConfig{}, pioneer_camera(), pioneer_laser());
  std::vector<perception::TimedScan> scans;
  scheduler.add_periodic("stack", world.step_ns(), world.step_ns(), [&](const sim::Tick&) {
    drivers::LaserScan scan;
    while (sensors.laser().next_scan(&scan)) scans.push_back({scan, sensors.base().odometry().pose});
  });
  scheduler.run_until(20 * drivers::kNsPerSecond);
  const auto cloud = fusion.laser_to_base(scans, drivers::Pose2D{}, nullptr);
  double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0}; int n[3] = {0, 0, 0};
  for (const auto& p : *cloud) {
    if (std::abs(p.x - 1.3f) > 0.1f || std::abs(p.y) > 0.05f || p.z < 0.005f || p.z > 0.11f) continue;
    const int col = p.y < -0.01f ? 0 : (p.y > 0.01f ? 2 : 1);
    sum[col] += p.x; sq[col] += p.x * p.x; ++n[col];
  }
  for (int k = 0; k < 3; ++k) {
    const double m = sum[k] / n[k];
    std::printf("col %d n=%d mean=%.5f sd=%.5f\n", k, n[k], m, std::sqrt(sq[k] / n[k] - m * m));
  }
  std::map<long, std::vector<double>> by_pitch;
  for (const auto& t : scans) by_pitch[std::lround(t.scan.pitch_rad * 1000)].push_back(t.scan.ranges_m[90]);
  for (const auto& [k, v] : by_pitch) {
    if (v.size() < 5) continue;
    double m = 0, q = 0;
    for (double r : v) m += r, q += r * r;
    m /= static_cast<double>(v.size());
    std::printf("pitch %ld mrad n=%zu mean=%.4f sd=%.4f\n", k, v.size(), m, std::sqrt(q / static_cast<double>(v.size()) - m * m));
  }
  std::printf("true front %.5f side %.5f\n", 1.3 - kCanRadius, 1.3 - std::sqrt(kCanRadius * kCanRadius - 0.0209 * 0.0209));
}

}  // namespace
