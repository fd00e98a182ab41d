// The fused cloud and the object detector (second paper, section 3,
// Algorithms 1 and 2) on what the simulated Pioneer's sensors deliver
// through the driver interfaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "perception/cloud_fusion.h"
#include "perception/object_detector.h"
#include "sim/world.h"
#include "testing/closed_loop.h"
#include "testing/sensor_scenes.h"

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
SceneRun run_can_scene(const Eigen::Vector2d& can_xy, std::uint64_t seed, drivers::TimeNs duration_ns,
                       const perception::DetectorConfig& detector = {}) {
  sim::WorldModel model = sim::test::empty_room();
  sim::test::add_cylinder(&model, "can", {can_xy.x(), can_xy.y(), kCanLength / 2}, kCanRadius, kCanLength, "grey", true);
  sim::test::ClosedLoopOptions options;
  options.seed = seed;
  options.threads = 1;
  sim::test::ClosedLoop loop(std::move(model), options);
  sim::SimSensors& sensors = loop.sensors();

  perception::CloudFusion fusion(perception::FusionConfig{}, pioneer_camera(), pioneer_laser());
  std::vector<perception::TimedScan> scans;
  SceneRun run;
  // First tick one step in, at the first physics step.
  loop.add_stack([&](drivers::TimeNs) {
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
  }, loop.world().step_ns());
  loop.run_for_ns(duration_ns);
  const sim::World& world = loop.world();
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

// Section 3.3's use case: the object nearest the robot, its centroid and its
// bounding box. The can (6.6 cm wide, 12 cm tall) is 1.3 m ahead, below the
// stereo pair's field of view (the camera looks level from 0.52 m with a
// 7.5 degree half-height, so the image's lower edge passes 35 cm above the
// floor there): only the nodding laser sees it, three 1-degree beams wide,
// each beam on it at a few pitches per sweep. The completions do the rest:
// the box down to the floor, the axis from the silhouette.
TEST(ObjectsInSim, TheNearestObjectIsTheCanWithItsCentreAndBoxWithin2cm) {
  const SceneRun run = run_can_scene({1.3, 0.0}, 7, 1500 * drivers::kNsPerMillisecond);
  EXPECT_GE(run.cycles, 7);       // 5 Hz frames for 1.5 s
  EXPECT_EQ(run.max_stored, 4u);  // k - 1 past clouds
  EXPECT_EQ(run.stats.past_accepted + run.stats.past_rejected, 4u);
  ASSERT_FALSE(run.objects.empty());
  const perception::DetectedObject& can = run.objects.front();
  EXPECT_TRUE(can.cylinder_fit);
  const Eigen::Vector3d half(kCanRadius, kCanRadius, kCanLength / 2);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(can.centroid[axis], run.can[axis], 0.02) << "centroid, axis " << axis;
    EXPECT_NEAR(can.min[axis], run.can[axis] - half[axis], 0.02) << "box min, axis " << axis;
    EXPECT_NEAR(can.max[axis], run.can[axis] + half[axis], 0.02) << "box max, axis " << axis;
  }
  EXPECT_NEAR(can.closest_distance_m, run.can.x() - kCanRadius, 0.02);
}

// Why the completion: the laser's points cover the can's near side only.
TEST(ObjectsInSim, WithoutTheCompletionTheCanLooksHalfAsDeepAndTooNear) {
  perception::DetectorConfig raw;
  raw.complete_upright_cylinders = false;
  const SceneRun run = run_can_scene({1.3, 0.0}, 7, 1500 * drivers::kNsPerMillisecond, raw);
  ASSERT_FALSE(run.objects.empty());
  const perception::DetectedObject& can = run.objects.front();
  EXPECT_LT(can.max.x() - can.min.x(), 0.05);        // 6.6 cm deep in truth
  EXPECT_LT(can.centroid.x(), run.can.x() - 0.015);  // about 2r/pi in front of the axis
}

}  // namespace
