// What the simulated stereo pair can and cannot measure (issue 16): the
// matcher's near limit, and the second paper's Figure 5 bar, which the
// stereo pair sees and the level laser does not (sec. 6).
#include <gtest/gtest.h>

#include <algorithm>

#include "perception/cloud_fusion.h"
#include "sim/world_model.h"
#include "testing/closed_loop.h"
#include "testing/sensor_scenes.h"
#include "testing/test_paths.h"

namespace {

// One frame of the robot at the origin facing +x: the share of the left
// image's pixels with a disparity.
double depth_fraction(sim::WorldModel model, const sim::SensorsConfig& sensors) {
  sim::test::ClosedLoopOptions options;
  options.sensors = sensors;
  options.threads = 1;
  sim::test::ClosedLoop loop(std::move(model), options);
  drivers::StereoFrame frame;
  bool got = false;
  loop.add_stack([&](drivers::TimeNs) { got = got || loop.sensors().stereo().next_frame(&frame); }, loop.world().step_ns());
  loop.run_for_ns(300 * drivers::kNsPerMillisecond);
  EXPECT_TRUE(got);
  const auto valid = std::count_if(frame.disparity_px.begin(), frame.disparity_px.end(), [](float d) { return d > 0; });
  return static_cast<double>(valid) / static_cast<double>(std::max<std::size_t>(1, frame.disparity_px.size()));
}

// A textured wall `z` in front of the left camera, filling its view.
sim::WorldModel wall_at(double z) {
  sim::WorldModel w = sim::test::empty_room();
  const double camera_x = perception::CameraMount{}.optical_in_base.translation().x();
  sim::test::add_box(&w, "wall", {camera_x + z + 0.05, 0.0, 1.0}, {0.1, 4.0, 2.0}, "grey");
  return w;
}

// Nothing nearer than f b / max_disparity has depth (the matcher searches no
// farther): 0.85 m with the default 128 px over the 20 degree, 320 px camera
// and its 12 cm baseline, 0.43 m with 256 (stereo_image_proc's largest
// disparity_range). Only speckles (wrong matches, anywhere in the range)
// give a pixel depth inside it. Just beyond it only the strip both cameras
// see has depth: (width - disparity) / width of the image. 256 was measured
// on the viewpoint family and kept out of the default (docs/viewpoint.md):
// its speckles fall nearer, where they block.
TEST(StereoInSim, NothingNearerThanTheMatchersSearchRangeHasDepth) {
  EXPECT_EQ(sim::SensorsConfig{}.stereo.max_disparity_px, 128.0);
  for (const double max_disparity : {128.0, 256.0}) {
    sim::SensorsConfig sensors;
    sensors.stereo.max_disparity_px = max_disparity;
    const double fx = sensors.stereo.width / 2.0 / std::tan(sensors.stereo.hfov_deg / 2.0 * M_PI / 180.0);
    const double near = fx * 0.12 / max_disparity;
    EXPECT_LT(depth_fraction(wall_at(0.9 * near), sensors), 1.5 * sensors.stereo.speckle_rate) << max_disparity;
    const double overlap = 1.0 - max_disparity / 1.1 / sensors.stereo.width;  // the disparity at 1.1 near
    EXPECT_GT(depth_fraction(wall_at(1.1 * near), sensors), 0.9 * overlap) << max_disparity;
  }
}

// Figure 5: "This bar cannot be perceived by the laser scanner because it is
// above its scanning plane, whereas it is correctly perceived by the stereo
// camera." From the start pose of paper_figure5_viewpoint the fused cloud
// holds camera points on the bar (0.425-0.475 m high, 1.6 m ahead) and no
// laser point there.
TEST(StereoInSim, TheFigure5BarIsSeenByTheStereoPairAndNotByTheLevelLaser) {
  sim::WorldModel model = sim::load_world(sim::test::source_dir() / "worlds/figure5_box.yaml", sim::test::repo_resolver());
  sim::test::ClosedLoopOptions options;
  options.sensors.laser.servo.pitch_min_rad = options.sensors.laser.servo.pitch_max_rad = 0.0;  // the LMS100, level
  options.threads = 1;
  sim::test::ClosedLoop loop(std::move(model), options);
  perception::CloudFusion fusion(perception::FusionConfig{}, perception::CameraMount{}, perception::LaserMount{});
  std::vector<perception::TimedScan> scans;
  int camera_on_bar = 0, laser_on_bar = 0, laser_points = 0;
  loop.add_stack([&](drivers::TimeNs) {
    drivers::LaserScan scan;
    while (loop.sensors().laser().next_scan(&scan)) scans.push_back({scan, loop.sensors().base().odometry().pose});
    drivers::StereoFrame frame;
    while (loop.sensors().stereo().next_frame(&frame)) {
      const perception::Cloud& cloud = fusion.cycle(frame, scans, loop.sensors().base().odometry().pose);
      scans.clear();
      camera_on_bar = laser_on_bar = laser_points = 0;
      for (const auto& p : cloud.points) {
        const bool on_bar = p.x > 1.52 && p.x < 1.68 && p.y > -0.97 && p.y < -0.13 && p.z > 0.40 && p.z < 0.50;
        const bool laser = perception::is_laser_point(p);
        laser_points += laser;
        (laser ? laser_on_bar : camera_on_bar) += on_bar;
      }
    }
  }, loop.world().step_ns());
  loop.run_for_ns(1000 * drivers::kNsPerMillisecond);
  EXPECT_GT(laser_points, 100);   // the laser works: the box and the walls
  EXPECT_EQ(laser_on_bar, 0);     // above its plane
  EXPECT_GT(camera_on_bar, 20);   // in the camera's view and range
}

}  // namespace
