// The sensors behind the driver interfaces, in lockstep with the world.
#include "sim/sim_sensors.h"

#include <gtest/gtest.h>

#include <numbers>

#include "testing/sensor_scenes.h"

namespace sim {
namespace {

struct Rig {
  WorldModel model;
  RobotModel robot = test::pioneer();
  std::unique_ptr<World> world;
  std::unique_ptr<SimSensors> sensors;
  Scheduler scheduler;

  Rig(WorldModel w, const SensorsConfig& config, std::uint64_t seed, int threads) : model(std::move(w)) {
    world = std::make_unique<World>(model, &robot, RobotPlacement{});
    scheduler.add_periodic("physics", world->step_ns(), world->step_ns(), [this](const Tick&) { world->step(); });
    sensors = std::make_unique<SimSensors>(world.get(), config, seed, threads);
    sensors->register_clients(&scheduler, world->step_ns());
  }
};

WorldModel cluttered() {
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {3.05, 0, 1}, {0.1, 6, 2}, "grey");
  test::add_cylinder(&w, "can", {1.2, 0.1, 0.06}, 0.033, 0.12, "grey", true);
  test::add_cylinder(&w, "leg", {1.8, -0.4, 0.36}, 0.02, 0.72, "chrome");
  return w;
}

std::vector<drivers::LaserScan> drain(drivers::LaserDriver& laser) {
  std::vector<drivers::LaserScan> out;
  drivers::LaserScan s;
  while (laser.next_scan(&s)) out.push_back(s);
  return out;
}

TEST(SimSensors, DeliverScansFramesAndOdometryThroughTheDriverInterfaces) {
  Rig rig(cluttered(), SensorsConfig{}, 11, 1);
  rig.sensors->base().send(drivers::VelocityCommand{0, "base_link", 0.2, 0.0});
  rig.scheduler.run_until(drivers::kNsPerSecond);
  const auto scans = drain(rig.sensors->laser());
  EXPECT_EQ(scans.size(), 75u);  // 1 s / 13.32 ms
  drivers::StereoFrame frame;
  int frames = 0;
  while (rig.sensors->stereo().next_frame(&frame)) ++frames;
  EXPECT_EQ(frames, 4);  // 5 Hz, the queue keeps the last 4 of the 6
  EXPECT_GT(rig.sensors->base().odometry().pose.x_m, 0.1);
  // The servo nods: the scans' pitches span the area of interest.
  double lo = 1e9, hi = -1e9;
  for (const auto& s : scans) lo = std::min(lo, s.pitch_rad), hi = std::max(hi, s.pitch_rad);
  EXPECT_LT(lo, -0.15);
  EXPECT_GT(hi, 0.5);
  // A servo command narrows it.
  rig.sensors->laser().send(drivers::ServoCommand{0, "laser_mount", 0.0, 0.1, 0.0175});
  rig.scheduler.run_until(2 * drivers::kNsPerSecond);
  const auto later = drain(rig.sensors->laser());
  for (std::size_t k = 20; k < later.size(); ++k) {
    EXPECT_GE(later[k].pitch_rad, -0.002);
    EXPECT_LE(later[k].pitch_rad, 0.102);
  }
}

TEST(SimSensors, TheBaseKeepsTheLastSecondOfOdometryReadings) {
  SensorsConfig config;
  config.laser_enabled = config.stereo_enabled = false;
  Rig rig(test::empty_room(), config, 41, 1);
  const drivers::BaseDriver& base = rig.sensors->base();
  ASSERT_EQ(base.odometry_history().size(), 1u);  // the reading at the start
  rig.sensors->base().send(drivers::VelocityCommand{0, "base_link", 0.3, 0.0});
  rig.scheduler.run_until(3 * drivers::kNsPerSecond);
  const drivers::OdometryHistory& h = base.odometry_history();
  ASSERT_EQ(h.size(), 51u);  // one per 20 ms publication over the last second, both ends included
  EXPECT_EQ(h.newest().stamp_ns, base.odometry().stamp_ns);
  EXPECT_EQ(h.newest().pose.x_m, base.odometry().pose.x_m);
  EXPECT_EQ(h[0].stamp_ns, 2 * drivers::kNsPerSecond);
  for (std::size_t k = 1; k < h.size(); ++k) {
    EXPECT_EQ(h[k].stamp_ns - h[k - 1].stamp_ns, 20 * drivers::kNsPerMillisecond);
    EXPECT_GT(h[k].pose.x_m, h[k - 1].pose.x_m);  // each publication, not the latest repeated
  }
}

TEST(SimSensors, SameOutputOnTwoRunsAndForOneAndTwoThreads) {
  std::vector<std::uint64_t> hashes;
  for (int threads : {1, 2, 1}) {
    Rig rig(cluttered(), SensorsConfig{}, 12, threads);
    rig.world->set_velocity_command(drivers::VelocityCommand{0, "base_link", 0.3, 0.2});
    rig.scheduler.run_until(2 * drivers::kNsPerSecond);
    hashes.push_back(rig.sensors->output_hash());
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[0], hashes[2]);
  Rig other_seed(cluttered(), SensorsConfig{}, 13, 1);
  other_seed.world->set_velocity_command(drivers::VelocityCommand{0, "base_link", 0.3, 0.2});
  other_seed.scheduler.run_until(2 * drivers::kNsPerSecond);
  EXPECT_NE(other_seed.sensors->output_hash(), hashes[0]);  // the seed reaches the noise
}

TEST(SimSensors, AddingASensorDoesNotChangeAnothersNoise) {
  SensorsConfig with_stereo, without_stereo;
  without_stereo.stereo_enabled = false;
  Rig a(cluttered(), with_stereo, 21, 1), b(cluttered(), without_stereo, 21, 1);
  a.scheduler.run_until(500 * drivers::kNsPerMillisecond);
  b.scheduler.run_until(500 * drivers::kNsPerMillisecond);
  const auto sa = drain(a.sensors->laser()), sb = drain(b.sensors->laser());
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) EXPECT_EQ(sa[k].ranges_m, sb[k].ranges_m) << "scan " << k;
  EXPECT_THROW(b.sensors->stereo(), std::logic_error);
}

TEST(SimSensors, OdometryDriftsAndSlipsAsConfigured) {
  // A 90 degree turn on the spot and 2 m forward: the scale errors bias the
  // heading, the slip scatters it; the exact odometry stays exact.
  SensorsConfig config;
  config.laser_enabled = config.stereo_enabled = false;
  Rig rig(test::empty_room(), config, 31, 1);
  rig.world->set_velocity_command(drivers::VelocityCommand{0, "base_link", 0.0, 0.5});
  rig.scheduler.run_until(3'141'592'654LL + 200'000'000LL);  // pi s at 0.5 rad/s plus the ramp
  rig.world->set_velocity_command(drivers::VelocityCommand{0, "base_link", 0.4, 0.0});
  rig.scheduler.run_until(9 * drivers::kNsPerSecond);
  const drivers::Odometry truth = rig.world->odometry();
  const drivers::Odometry noisy = rig.sensors->base().odometry();
  EXPECT_GT(std::hypot(truth.pose.x_m, truth.pose.y_m), 1.5);
  const double heading_error = std::remainder(noisy.pose.yaw_rad - truth.pose.yaw_rad, 2 * std::numbers::pi);
  const double position_error = std::hypot(noisy.pose.x_m - truth.pose.x_m, noisy.pose.y_m - truth.pose.y_m);
  EXPECT_GT(std::fabs(heading_error), 0.002);  // imperfect, as section 4.4.2 assumes
  EXPECT_LT(std::fabs(heading_error), 0.1);    // but an odometry, not noise
  EXPECT_GT(position_error, 0.002);
  EXPECT_LT(position_error, 0.2);
}

}  // namespace
}  // namespace sim
