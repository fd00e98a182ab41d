// Closed-loop experiments with the second paper's stack: fused cloud,
// layered costmap, DWA and viewpoint planning (sections 3-6).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <set>

#include "stack/viewpoint_stack.h"
#include "testing/closed_loop.h"
#include "testing/sensor_scenes.h"

namespace nodsim_test {
namespace {

sim::test::ClosedLoopOptions seeded(std::uint64_t seed) {
  sim::test::ClosedLoopOptions options;
  options.seed = seed;
  return options;
}

struct ViewpointLoop {
  sim::test::ClosedLoop loop;
  std::unique_ptr<stack::ViewpointStack> stack;
  double side_passed = 0.0;  // the robot's y where it went by the target's depth (m)

  ViewpointLoop(sim::WorldModel w, const stack::ViewpointStackConfig& config, std::uint64_t seed = 1)
      : loop(std::move(w), seeded(seed)) {
    loop.on_step([this](const sim::World& world) {
      const Eigen::Vector3d p = world.robot_state().pose.translation();
      if (std::fabs(p.x() - 1.6) < 0.15 && std::fabs(p.y()) > std::fabs(side_passed)) side_passed = p.y();
    });
    sim::SimSensors& sensors = loop.sensors();
    stack = std::make_unique<stack::ViewpointStack>(config, &sensors.laser(), &sensors.stereo(), &sensors.base());
    loop.add_stack([s = stack.get()](drivers::TimeNs now_ns) { s->tick(now_ns); });
  }
  bool run_until_done(double seconds) {
    return loop.run_until(seconds, [this] {
      const auto s = stack->state();
      return s == stack::ViewpointStack::State::kReached || s == stack::ViewpointStack::State::kUnreachable;
    });
  }
  drivers::Pose2D pose() const { return loop.pose(); }
  const std::set<std::string>& touched() const { return loop.touched(); }
};

// The second paper's Figure 5: a box to look behind, with a bar protruding
// on its right at 0.45 m, above the level laser's plane and below the
// robot's top. Only the stereo pair can see the bar.
sim::WorldModel figure5_scene() {
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_box(&w, "target", {1.6, 0.0, 0.2}, {0.3, 0.3, 0.4}, "grey");
  sim::test::add_box(&w, "bar", {1.6, -0.55, 0.45}, {0.06, 0.8, 0.05}, "grey");
  sim::test::add_box(&w, "bar_post", {1.6, -0.93, 0.2}, {0.04, 0.04, 0.4}, "grey");
  return w;
}

TEST(Figure5, TheRobotReachesTheBackOfTheObjectFromTheFreeSide) {
  ViewpointLoop loop(figure5_scene(), stack::ViewpointStackConfig{});
  const bool done = loop.run_until_done(60.0);
  ASSERT_TRUE(done) << "still at " << loop.pose().x_m << ", " << loop.pose().y_m;
  EXPECT_EQ(loop.stack->state(), stack::ViewpointStack::State::kReached);
  const drivers::Pose2D p = loop.pose();
  EXPECT_GT(p.x_m, 1.6 + 0.15);  // behind the target
  EXPECT_GT(std::fabs(std::remainder(p.yaw_rad, 2 * std::numbers::pi)), 2.5);  // facing back toward the start
  EXPECT_GT(loop.side_passed, 0.3);  // by the free (left) side: the bar is on the right
  EXPECT_FALSE(loop.touched().count("bar"));
  EXPECT_FALSE(loop.touched().count("bar_post"));
  EXPECT_FALSE(loop.touched().count("target"));
}

// Table 3's compute model (stack/compute_model.h) holds the paper's figures
// for a frame of the Figure 5 scene: 6.44 s for Algorithm 1 and the
// acquisition on the laptop, "almost halves" without SOR, "under 1 s"
// distributed (sec. 3.2).
TEST(ComputeModel, AFrameCostsWhatSection3Says) {
  const stack::ComputeModelConfig laptop;
  EXPECT_NEAR(drivers::ns_to_seconds(stack::frame_job_ns(laptop, 19'400, 4, true)), 6.44, 0.01);
  EXPECT_NEAR(drivers::ns_to_seconds(stack::frame_job_ns(laptop, 19'400, 4, false)), 3.44, 0.01);
  stack::ComputeModelConfig workstation;
  workstation.distributed = true;
  EXPECT_LT(drivers::ns_to_seconds(stack::frame_job_ns(workstation, 19'400, 4, false)), 1.0);
  EXPECT_GT(stack::frame_job_ns(laptop, 40'000, 4, true), stack::frame_job_ns(laptop, 19'400, 4, true));  // SOR grows with the points
}

// On board, a frame job holds the control steps back: the commands reach
// the base in bursts with gaps as long as a frame's processing (the paper's
// "the robot requires a new command before the time-out elapses"); off the
// robot they come every control period.
TEST(ComputeModel, OnBoardTheCommandsComeWithGapsOfAFramesProcessing) {
  for (const bool distributed : {false, true}) {
    stack::ViewpointStackConfig config;
    config.fusion.sor_enabled = false;
    config.fusion.speckle_size = 100;
    config.compute.enabled = true;
    config.compute.distributed = distributed;
    sim::test::ClosedLoop loop(figure5_scene(), seeded(1));
    sim::SimSensors& sensors = loop.sensors();
    stack::ViewpointStack s(config, &sensors.laser(), &sensors.stereo(), &sensors.base());
    drivers::TimeNs last_ns = -1, longest_gap_ns = 0;
    std::int64_t commands = 0;
    loop.add_stack([&](drivers::TimeNs now) {
      s.tick(now);
      if (sensors.commands_received() == commands) return;
      commands = sensors.commands_received();
      if (last_ns >= 0) longest_gap_ns = std::max(longest_gap_ns, now - last_ns);
      last_ns = now;
    });
    loop.run_for(12.0);
    if (distributed) EXPECT_LT(drivers::ns_to_seconds(longest_gap_ns), 0.2);
    else EXPECT_GT(drivers::ns_to_seconds(longest_gap_ns), 3.0);
    EXPECT_GE(s.cycles(), distributed ? 10u : 2u);
  }
}

TEST(Goal, AnUnreachableGoalIsReportedAndTheRobotStops) {
  sim::WorldModel w = sim::test::empty_room();
  // A closed ring of boxes around (2, 0).
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * std::numbers::pi * k / 16;
    sim::test::add_box(&w, "ring_" + std::to_string(k), {2.0 + 0.6 * std::cos(a), 0.6 * std::sin(a), 0.3}, {0.3, 0.3, 0.6}, "grey");
  }
  stack::ViewpointStackConfig config;
  config.goal = drivers::Pose2D{2.0, 0.0, 0.0};
  ViewpointLoop loop(w, config);
  ASSERT_TRUE(loop.run_until_done(40.0));
  EXPECT_EQ(loop.stack->state(), stack::ViewpointStack::State::kUnreachable);
  EXPECT_TRUE(loop.touched().empty());
}

// Once the task has ended the stack drops its frames (idle_when_done, the
// default): the robot stands where it was, and the cycles stop; with
// idle_when_done false the stack keeps processing them to the end.
std::size_t cycles_after_reaching(bool idle_when_done, drivers::Pose2D* still_at) {
  stack::ViewpointStackConfig config;
  config.goal = drivers::Pose2D{1.0, 0.0, 0.0};
  config.idle_when_done = idle_when_done;
  ViewpointLoop loop(sim::test::empty_room(), config);
  EXPECT_TRUE(loop.run_until_done(20.0));
  EXPECT_EQ(loop.stack->state(), stack::ViewpointStack::State::kReached);
  const std::size_t at_the_end = loop.stack->cycles();
  const drivers::Pose2D reached = loop.pose();
  loop.loop.run_for(5.0);
  *still_at = loop.pose();
  EXPECT_NEAR(still_at->x_m, reached.x_m, 0.02);  // what braking from the last command leaves
  EXPECT_NEAR(still_at->y_m, reached.y_m, 0.02);
  EXPECT_EQ(loop.stack->state(), stack::ViewpointStack::State::kReached);
  return loop.stack->cycles() - at_the_end;
}

TEST(Goal, AfterTheTaskEndsTheStackDropsItsFramesAndTheRobotStands) {
  drivers::Pose2D idle_pose, busy_pose;
  EXPECT_EQ(cycles_after_reaching(true, &idle_pose), 0u);
  EXPECT_GE(cycles_after_reaching(false, &busy_pose), 20u);  // 5 s of 5 Hz frames
  EXPECT_EQ(idle_pose.x_m, busy_pose.x_m);  // the same commands either way: the same run
  EXPECT_EQ(idle_pose.yaw_rad, busy_pose.yaw_rad);
}

// Issue 13, class 5: a goal that is unreachable for a moment (a box across
// the corridor, carried away at 1.5 s) is reached after re-planning; with
// max_retries 0 (the old behaviour: the first "unreachable" ends the task)
// the robot never leaves.
sim::WorldModel blocked_corridor() {
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_box(&w, "wall_left", {0.6, 0.65, 0.3}, {7.0, 0.1, 0.6}, "grey");
  sim::test::add_box(&w, "wall_right", {0.6, -0.65, 0.3}, {7.0, 0.1, 0.6}, "grey");
  sim::test::add_box(&w, "end_wall", {4.2, 0.0, 0.3}, {0.1, 1.4, 0.6}, "grey");
  sim::test::add_box(&w, "blocker", {1.5, 0.0, 0.3}, {0.3, 1.2, 0.6}, "grey");
  w.bodies.back().is_static = false;  // carried away: a body with mass
  w.bodies.back().mass_kg = 5.0;
  return w;
}

drivers::Pose2D run_blocked_corridor(int max_retries, stack::ViewpointStack::State* state, bool face_goal = true) {
  stack::ViewpointStackConfig config;
  config.goal = drivers::Pose2D{3.0, 0.0, 0.0};
  config.viewpoint.max_retries = max_retries;
  config.viewpoint.face_goal_while_waiting = face_goal;
  ViewpointLoop loop(blocked_corridor(), config);
  bool moved = false;
  loop.loop.on_step([&moved, &loop](const sim::World& world) {
    if (!moved && world.time_ns() >= drivers::seconds_to_ns(1.5)) {
      loop.loop.world().set_body_pose("blocker", Eigen::Isometry3d(Eigen::Translation3d(1.5, 8.0, 0.3)));
      moved = true;
    }
  });
  loop.run_until_done(40.0);
  *state = loop.stack->state();
  EXPECT_TRUE(loop.touched().empty());
  return loop.pose();
}

TEST(Goal, AMomentarilyBlockedGoalIsReachedAfterReplanning) {
  stack::ViewpointStack::State state{};
  const drivers::Pose2D p = run_blocked_corridor(3, &state);
  EXPECT_EQ(state, stack::ViewpointStack::State::kReached);
  EXPECT_NEAR(p.x_m, 3.0, 0.3);
  const drivers::Pose2D old = run_blocked_corridor(0, &state);
  EXPECT_EQ(state, stack::ViewpointStack::State::kUnreachable);
  EXPECT_LT(old.x_m, 0.5);
}

// The blocker's marks close the corridor for good unless a sensor sees
// its cells again: DWA left the robot facing the side wall, and the costmap
// keeps what no sensor observes (class 3). Turning toward the goal while
// waiting to re-plan lets the camera see the way is clear; standing still
// does not.
TEST(Goal, TurningTowardTheGoalWhileWaitingSeesTheBlockerGone) {
  stack::ViewpointStack::State state{};
  const drivers::Pose2D p = run_blocked_corridor(3, &state, true);
  EXPECT_EQ(state, stack::ViewpointStack::State::kReached);
  EXPECT_NEAR(p.x_m, 3.0, 0.3);
  run_blocked_corridor(3, &state, false);
  EXPECT_EQ(state, stack::ViewpointStack::State::kUnreachable);
}

}  // namespace
}  // namespace nodsim_test
