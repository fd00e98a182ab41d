// The closed loop's contract: its clients' order and timing, contacts, and
// the predicate runs the integration tests stop on.
#include "testing/closed_loop.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "testing/sensor_scenes.h"

namespace sim::test {
namespace {

TEST(ClosedLoop, TheStackTicksEveryStepAndSeesTheWorldSteppedToItsTime) {
  ClosedLoop loop(empty_room());
  const drivers::TimeNs step = loop.world().step_ns();
  std::vector<drivers::TimeNs> ticks, world_times;
  int steps_observed = 0;
  loop.on_step([&](const World&) { ++steps_observed; });
  loop.add_stack([&](drivers::TimeNs now_ns) {
    ticks.push_back(now_ns);
    world_times.push_back(loop.world().time_ns());
  });
  loop.run_for_ns(20 * step);
  ASSERT_GE(ticks.size(), 20u);
  EXPECT_EQ(ticks.front(), 0);  // attached at t = 0, as a scenario's stack is
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_EQ(world_times[i], ticks[i]) << "tick " << i;  // physics first
    if (i > 0) {
      EXPECT_EQ(ticks[i] - ticks[i - 1], step);
    }
  }
  EXPECT_EQ(steps_observed, loop.world().steps());
}

TEST(ClosedLoop, AStackCanStartLater) {
  ClosedLoop loop(empty_room());
  const drivers::TimeNs step = loop.world().step_ns();
  std::vector<drivers::TimeNs> ticks;
  loop.add_stack([&](drivers::TimeNs now_ns) { ticks.push_back(now_ns); }, step);
  loop.run_for_ns(5 * step);
  ASSERT_FALSE(ticks.empty());
  EXPECT_EQ(ticks.front(), step);
}

TEST(ClosedLoop, OneStackOnly) {
  ClosedLoop loop(empty_room());
  loop.add_stack([](drivers::TimeNs) {});
  EXPECT_THROW(loop.add_stack([](drivers::TimeNs) {}), std::logic_error);
}

TEST(ClosedLoop, TheStackReadsTheSimDrivers) {
  ClosedLoop loop(empty_room());
  int scans = 0;
  loop.add_stack([&](drivers::TimeNs) {
    drivers::LaserScan scan;
    while (loop.sensors().laser().next_scan(&scan)) ++scans;
  });
  loop.run_for(0.5);
  EXPECT_GT(scans, 0);
}

TEST(ClosedLoop, ContactsLeaveTheFloorsOut) {
  WorldModel w = empty_room();
  add_box(&w, "wall", {0.6, 0.0, 0.3}, {0.1, 2.0, 0.6}, "grey");
  ClosedLoop loop(std::move(w));
  loop.sensors().base().send(drivers::VelocityCommand{0, "base_link", 0.3, 0.0});
  const bool hit = loop.run_until(4.0, [&] { return loop.touched().count("wall") > 0; });
  EXPECT_TRUE(hit) << "at " << loop.position().transpose();
  EXPECT_FALSE(loop.touched().count("floor"));
}

TEST(ClosedLoop, RunUntilChecksEvery100MsAndStopsAtTheLimit) {
  ClosedLoop loop(empty_room());
  EXPECT_TRUE(loop.run_until(1.0, [&] { return loop.now_ns() >= 300 * drivers::kNsPerMillisecond; }));
  EXPECT_EQ(loop.now_ns(), 300 * drivers::kNsPerMillisecond);
  EXPECT_FALSE(loop.run_until(0.5, [] { return false; }));
  EXPECT_EQ(loop.now_ns(), 800 * drivers::kNsPerMillisecond);
}

TEST(ClosedLoop, PoseIsThePlanarPartOfTheTruePose) {
  ClosedLoopOptions options;
  options.start = RobotPlacement{{1.0, -0.5, 0.3}, 0.0};
  ClosedLoop loop(empty_room(), options);
  const drivers::Pose2D p = loop.pose();
  const Eigen::Isometry3d truth = loop.world().robot_state().pose;
  EXPECT_EQ(p.x_m, truth.translation().x());
  EXPECT_EQ(p.y_m, truth.translation().y());
  EXPECT_EQ(p.yaw_rad, drivers::yaw_of(truth));
  EXPECT_EQ(loop.position(), truth.translation());
  // Bullet keeps poses in single precision.
  EXPECT_NEAR(p.x_m, 1.0, 1e-6);
  EXPECT_NEAR(p.y_m, -0.5, 1e-6);
  EXPECT_NEAR(p.yaw_rad, 0.3, 1e-6);
}

}  // namespace
}  // namespace sim::test
