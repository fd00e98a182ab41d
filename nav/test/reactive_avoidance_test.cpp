// Every transition of the behaviours' state machine (header:
// nav/reactive_avoidance.h; docs/reactive.md), with maps placed by hand and
// odometry stepped by hand.
#include "nav/reactive_avoidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "map_points.h"

namespace nav {
namespace {

using perception::VirtualMap;
using test::add_segment;
using test::map_with;
using State = ReactiveState;

constexpr drivers::TimeNs kPeriodNs = 50'000'000;  // the stack's 20 Hz

drivers::VelocityCommand straight(double v) { return {0, "base_link", v, 0.0}; }

// Steps the behaviours at 20 Hz with odometry the test moves by hand.
struct Driver {
  explicit Driver(const ReactiveConfig& c = test::laid_out_config()) : r(c) {}
  drivers::VelocityCommand step(const VirtualMap& m, double desired = 0.3) {
    now += kPeriodNs;
    odom.stamp_ns = now;
    return r.step(m, straight(desired), odom, now);
  }
  // Moves the odometry as the last command would over one period (a base
  // with no acceleration limit), then steps.
  drivers::VelocityCommand follow(const VirtualMap& m, const drivers::VelocityCommand& last, double desired = 0.3) {
    const double dt = drivers::ns_to_seconds(kPeriodNs);
    odom.linear_mps = last.linear_mps;
    odom.pose.x_m += std::cos(odom.pose.yaw_rad) * last.linear_mps * dt;
    odom.pose.y_m += std::sin(odom.pose.yaw_rad) * last.linear_mps * dt;
    odom.pose.yaw_rad += last.angular_radps * dt;
    return step(m, desired);
  }
  ReactiveAvoidance r;
  drivers::Odometry odom;
  drivers::TimeNs now = 0;
};

// A wall across the corridor `at_m` ahead of the front.
VirtualMap wall_ahead(double at_m, double from_y = -0.6, double to_y = 0.6) {
  const ReactiveConfig c = test::laid_out_config();
  VirtualMap m = map_with({});
  add_segment(&m, {c.front_m + at_m, from_y}, {c.front_m + at_m, to_y}, 0.01);
  return m;
}

// Points the footprint's corners would sweep whichever way it turns:
// beside both front corners (turn_is_safe's test cases).
VirtualMap hemmed_in_map(double wall_at_m) {
  VirtualMap m = wall_ahead(wall_at_m);
  for (const auto& p : {Eigen::Vector3d(0.20, 0.24, 0.1), Eigen::Vector3d(0.20, -0.24, 0.1)}) m.insert(p);
  return m;
}

// A wall (or an edge) 8 cm behind the rear edge of the robot, added to `m`.
void add_wall_behind(VirtualMap* m) {
  const double x = -test::laid_out_config().back_m - 0.08;
  add_segment(m, {x, -0.5}, {x, 0.5}, 0.01);
}

// Hemmed in with a wall 0.2 m ahead, points beside both front corners and a
// wall behind: no turn and no back-off is safe.
VirtualMap boxed_in_map() {
  VirtualMap m = hemmed_in_map(0.2);
  add_wall_behind(&m);
  return m;
}

TEST(ReactiveDriving, AFreeCorridorPassesTheCommandThrough) {
  Driver d;
  const auto cmd = d.step(map_with({}));
  EXPECT_DOUBLE_EQ(cmd.linear_mps, 0.3);
  EXPECT_NEAR(cmd.angular_radps, 0.0, 1e-9);
  EXPECT_EQ(d.r.status(), "driving");
}

TEST(ReactiveDriving, SlowsDownBetweenTheDistancesButNeverBelowTheMinimumSpeed) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  // Standing: the distances are the paper's dto_max and dto_min.
  const double midway = (c.dto_max_m + c.dto_min_m) / 2;
  EXPECT_NEAR(d.step(wall_ahead(midway)).linear_mps, c.min_speed_mps + (0.3 - c.min_speed_mps) / 2, 1e-9);
  // Just outside the stop distance the ramp has reached min_speed, not zero:
  // the old ramp crept at ~1 cm/s for ever here (issue 12, class 1).
  Driver e;
  const auto near = e.step(wall_ahead(c.dto_min_m + 0.005));
  EXPECT_GE(near.linear_mps, c.min_speed_mps);
  EXPECT_EQ(e.r.state(), State::kDriving);
  // Outside the corridor's width: no effect on the speed.
  Driver f;
  EXPECT_DOUBLE_EQ(f.step(map_with({{c.front_m + midway, 0.6, 0.1}})).linear_mps, 0.3);
}

TEST(ReactiveDriving, SteersTowardFreeSpaceWithinItsBound) {
  const ReactiveConfig c = test::laid_out_config();
  VirtualMap m = map_with({});
  for (int deg = 10; deg <= 80; ++deg) {
    const double a = deg * std::numbers::pi / 180.0;
    m.insert({0.6 * std::cos(a), 0.6 * std::sin(a), 0.2});
  }
  Driver d;
  const auto cmd = d.step(m);
  EXPECT_LT(cmd.angular_radps, 0.0);
  EXPECT_GE(cmd.angular_radps, -c.max_angular_radps);
}

class ReactiveAtSpeed : public ::testing::TestWithParam<double> {};

TEST_P(ReactiveAtSpeed, TheStopDistanceGrowsWithTheSpeed) {
  const ReactiveConfig c = test::laid_out_config();
  const double v = GetParam();
  // Driving at v, an obstacle just inside stop_distance(v): stop now.
  Driver d;
  d.odom.linear_mps = v;
  const auto stop = d.step(wall_ahead(stop_distance_m(c, v) - 0.01), v);
  EXPECT_EQ(d.r.state(), State::kTurning);
  EXPECT_DOUBLE_EQ(stop.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(stop.angular_radps, 0.0);  // still rolling: no turn yet
  // Just outside it: keep going at least at min_speed.
  Driver e;
  e.odom.linear_mps = v;
  EXPECT_GE(e.step(wall_ahead(stop_distance_m(c, v) + 0.01), v).linear_mps, c.min_speed_mps);
  EXPECT_EQ(e.r.state(), State::kDriving);
}

TEST_P(ReactiveAtSpeed, ARobotThatBrakesAtAMaxComesToRestShortOfDtoMin) {
  // A point-mass robot that follows the commands within a_max, the wall
  // seen from 4 m away: it rests between dto_min and 5 cm closer. With the
  // paper's fixed distances it ran into the wall from 1.2 m/s.
  const ReactiveConfig c = test::laid_out_config();
  const double v = GetParam();
  ReactiveAvoidance r(c);
  drivers::Odometry odom;
  double x = 0.0, speed = v, command = v;  // x: the front's travel (m)
  const double wall = 4.0, dt = 0.001;
  for (drivers::TimeNs t = 0; t < 20 * drivers::kNsPerSecond; t += drivers::kNsPerMillisecond) {
    if (t % kPeriodNs == 0) {
      odom.linear_mps = speed;
      odom.pose.x_m = x;
      odom.stamp_ns = t;
      command = r.step(wall_ahead(wall - x), straight(v), odom, t).linear_mps;
    }
    speed += std::clamp(command - speed, -c.a_max_mps2 * dt, c.a_max_mps2 * dt);
    x += speed * dt;
  }
  EXPECT_NEAR(speed, 0.0, 1e-9);
  EXPECT_GE(wall - x, c.dto_min_m - 0.05) << "at " << v << " m/s";
  EXPECT_LE(wall - x, c.dto_min_m + 0.05) << "stopped early at " << v << " m/s";
  EXPECT_EQ(r.state(), State::kTurning);
}

INSTANTIATE_TEST_SUITE_P(Speeds, ReactiveAtSpeed, ::testing::Values(0.3, 0.6, 0.9, 1.2));

TEST(ReactiveTurning, StopsThenTurnsTowardFreeSpaceUntilTheCorridorIsFreePastResume) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  // A wall ahead and to the left, open to the right.
  VirtualMap blocked = map_with({});
  add_segment(&blocked, {c.front_m + 0.2, -0.3}, {c.front_m + 0.2, 2.0}, 0.02);
  const auto turn = d.step(blocked);
  EXPECT_EQ(d.r.status(), "turning");
  EXPECT_DOUBLE_EQ(turn.linear_mps, 0.0);
  EXPECT_LT(turn.angular_radps, 0.0);  // right
  // Hysteresis: free beyond the stop distance but not past resume, it keeps turning.
  const auto still = d.step(wall_ahead(c.resume_m - 0.05));
  EXPECT_DOUBLE_EQ(still.linear_mps, 0.0);
  EXPECT_EQ(d.r.state(), State::kTurning);
  const auto go = d.step(wall_ahead(c.resume_m + 0.05));
  EXPECT_EQ(d.r.state(), State::kDriving);
  EXPECT_GT(go.linear_mps, 0.0);
}

TEST(ReactiveTurning, WaitsUntilTheRobotStandsBeforeTurning) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  d.odom.linear_mps = 0.3;
  EXPECT_DOUBLE_EQ(d.step(wall_ahead(0.2)).angular_radps, 0.0);
  EXPECT_EQ(d.r.state(), State::kTurning);
  // Even a free corridor does not end the stop before the robot stands.
  EXPECT_EQ(d.step(wall_ahead(c.resume_m + 0.1)).angular_radps, 0.0);
  EXPECT_EQ(d.r.state(), State::kTurning);
  d.odom.linear_mps = 0.0;
  EXPECT_NE(d.step(wall_ahead(0.2)).angular_radps, 0.0);
}

TEST(ReactiveTurning, TurnsTheOtherWayWhenTheFreeSideWouldSweepTheFootprintIntoAPoint) {
  Driver d;
  // Free space to the left, but a point beside the front-left corner.
  VirtualMap m = map_with({{0.20, 0.24, 0.1}});
  add_segment(&m, {0.53, -2.0}, {0.53, 0.3}, 0.02);
  const auto cmd = d.step(m);
  EXPECT_EQ(d.r.state(), State::kTurning);
  EXPECT_LT(cmd.angular_radps, 0.0);  // right, although alpha points left
  EXPECT_GT(freespace_orientation(m, d.r.config()), 0.0);
}

TEST(ReactiveTurning, BacksOffWhenNeitherTurnIsSafeAndTheSpaceBehindIsFree) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  const auto cmd = d.step(hemmed_in_map(0.2));
  EXPECT_EQ(d.r.status(), "backing_off");
  EXPECT_DOUBLE_EQ(cmd.linear_mps, -c.backoff_speed_mps);
  EXPECT_DOUBLE_EQ(cmd.angular_radps, 0.0);
}

TEST(ReactiveTurning, ReportsBlockedWhenNoTurnAndNoBackOffIsSafe) {
  Driver d;
  const VirtualMap m = boxed_in_map();
  const auto cmd = d.step(m);
  EXPECT_EQ(d.r.status(), "blocked");
  EXPECT_DOUBLE_EQ(cmd.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(cmd.angular_radps, 0.0);
}

TEST(ReactiveTurning, GivesUpAfterAFullCircleWithoutAFreeCorridor) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  // A ring of obstacles 0.5 m round: every direction blocked within resume,
  // every turn safe.
  VirtualMap ring = map_with({});
  for (int deg = -180; deg < 180; ++deg) {
    const double a = deg * std::numbers::pi / 180.0;
    ring.insert({0.5 * std::cos(a), 0.5 * std::sin(a), 0.1});
  }
  auto cmd = d.step(ring);
  ASSERT_EQ(d.r.state(), State::kTurning);
  const int steps_per_circle = static_cast<int>(2 * std::numbers::pi / c.turn_rate_radps / 0.05);
  for (int i = 0; i < steps_per_circle - 5; ++i) cmd = d.follow(ring, cmd);
  EXPECT_EQ(d.r.state(), State::kTurning);  // not yet all round
  for (int i = 0; i < 10; ++i) cmd = d.follow(ring, cmd);
  EXPECT_EQ(d.r.status(), "blocked");
  EXPECT_DOUBLE_EQ(cmd.angular_radps, 0.0);
  // Blocked after a full circle: a safe turn is no reason to turn again ...
  for (int i = 0; i < 20; ++i) cmd = d.follow(ring, cmd);
  EXPECT_EQ(d.r.state(), State::kBlocked);
  // ... a free corridor is.
  cmd = d.follow(map_with({}), cmd);
  EXPECT_EQ(d.r.state(), State::kDriving);
  EXPECT_GT(cmd.linear_mps, 0.0);
}

TEST(ReactiveTurning, GivesUpWithinItsTimeBudgetWhenTheTurnMakesNoHeadway) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;  // odometry never turns: a wheel stuck, say
  d.step(wall_ahead(0.2));
  ASSERT_EQ(d.r.state(), State::kTurning);
  const double budget_s = 1.5 * 2 * std::numbers::pi / c.turn_rate_radps;
  int steps = 0;
  while (d.r.state() == State::kTurning && steps < 1000) d.step(wall_ahead(0.2)), ++steps;
  EXPECT_EQ(d.r.state(), State::kBlocked);
  EXPECT_NEAR(steps * 0.05, budget_s, 0.1);
}

TEST(ReactiveBackingOff, TurnsAgainAfterTheBackOffDistance) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  const VirtualMap m = hemmed_in_map(0.2);
  auto cmd = d.step(m);
  ASSERT_EQ(d.r.state(), State::kBackingOff);
  const int steps = static_cast<int>(std::ceil(c.backoff_m / c.backoff_speed_mps / 0.05));
  for (int i = 0; i < steps - 1; ++i) cmd = d.follow(m, cmd);
  EXPECT_EQ(d.r.state(), State::kBackingOff);
  cmd = d.follow(m, cmd);
  cmd = d.follow(m, cmd);
  // The map moved by hand stays as it is: from here the turn is still not
  // safe, so it backs off again (a second of max_backoffs), then reports blocked.
  EXPECT_NE(d.r.state(), State::kDriving);
  for (int i = 0; i < 200 && d.r.state() != State::kBlocked; ++i) cmd = d.follow(m, cmd);
  EXPECT_EQ(d.r.state(), State::kBlocked);
  EXPECT_NEAR(d.odom.pose.x_m, -c.max_backoffs * c.backoff_m, 0.02);  // backed off exactly twice
}

TEST(ReactiveBackingOff, StopsBackingWhenTheSpaceBehindIsNoLongerFree) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;
  auto cmd = d.step(hemmed_in_map(0.2));
  ASSERT_EQ(d.r.state(), State::kBackingOff);
  VirtualMap m = hemmed_in_map(0.2);
  m.insert({-c.back_m - 0.05, 0.0, 0.1});  // someone steps in behind
  cmd = d.follow(m, cmd);
  EXPECT_NE(d.r.state(), State::kBackingOff);
  EXPECT_GE(cmd.linear_mps, 0.0);
}

TEST(ReactiveBackingOff, TurnsAgainWithinItsTimeBudgetWhenTheBaseDoesNotMoveBack) {
  const ReactiveConfig c = test::laid_out_config();
  Driver d;  // odometry stands still: the base does not follow
  const VirtualMap m = hemmed_in_map(0.2);
  d.step(m);
  ASSERT_EQ(d.r.state(), State::kBackingOff);
  const double budget_s = 1.5 * c.backoff_m / c.backoff_speed_mps;
  int steps = 0;
  while (d.r.state() == State::kBackingOff && steps < 1000) d.step(m), ++steps;
  EXPECT_NE(d.r.state(), State::kBackingOff);
  EXPECT_NEAR(steps * 0.05, budget_s, 0.1);
}

TEST(ReactiveBackingOff, DrivesOnWhenTheCorridorClears) {
  Driver d;
  auto cmd = d.step(hemmed_in_map(0.2));
  ASSERT_EQ(d.r.state(), State::kBackingOff);
  cmd = d.follow(map_with({}), cmd);
  EXPECT_EQ(d.r.state(), State::kDriving);
  EXPECT_GT(cmd.linear_mps, 0.0);
}

TEST(ReactiveBlocked, TurnsAsSoonAsATurnBecomesSafe) {
  Driver d;
  const VirtualMap m = boxed_in_map();
  d.step(m);
  ASSERT_EQ(d.r.state(), State::kBlocked);
  EXPECT_EQ(d.step(m).angular_radps, 0.0);
  EXPECT_EQ(d.r.state(), State::kBlocked);
  // The point beside the front-right corner goes away: a right turn is safe.
  VirtualMap freed = wall_ahead(0.2);
  freed.insert({0.20, 0.24, 0.1});
  add_wall_behind(&freed);
  const auto cmd = d.step(freed);
  EXPECT_EQ(d.r.state(), State::kTurning);
  EXPECT_LT(cmd.angular_radps, 0.0);
}

TEST(ReactiveBlocked, BacksOffAsSoonAsTheSpaceBehindIsFree) {
  Driver d;
  const VirtualMap m = boxed_in_map();
  d.step(m);
  ASSERT_EQ(d.r.state(), State::kBlocked);
  // Whoever stood behind the robot walks away.
  const auto cmd = d.step(hemmed_in_map(0.2));
  EXPECT_EQ(d.r.state(), State::kBackingOff);
  EXPECT_LT(cmd.linear_mps, 0.0);
}

TEST(ReactiveBlocked, DrivesOnWhenTheCorridorClears) {
  Driver d;
  const VirtualMap m = boxed_in_map();
  d.step(m);
  ASSERT_EQ(d.r.state(), State::kBlocked);
  EXPECT_GT(d.step(map_with({})).linear_mps, 0.0);
  EXPECT_EQ(d.r.state(), State::kDriving);
}

TEST(ReactiveModes, ADesiredMotionThatIsNotForwardPassesThroughAndResetsTheMachine) {
  Driver d;
  d.step(wall_ahead(0.2));
  ASSERT_EQ(d.r.state(), State::kTurning);
  d.now += kPeriodNs;
  const drivers::VelocityCommand turn_in_place{0, "base_link", 0.0, 0.5};
  const auto cmd = d.r.step(wall_ahead(0.2), turn_in_place, d.odom, d.now);
  EXPECT_DOUBLE_EQ(cmd.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(cmd.angular_radps, 0.5);
  EXPECT_EQ(d.r.state(), State::kDriving);
}

TEST(ReactiveModes, EveryStateHasAStatusWord) {
  EXPECT_EQ(status_word(State::kDriving), "driving");
  EXPECT_EQ(status_word(State::kTurning), "turning");
  EXPECT_EQ(status_word(State::kBackingOff), "backing_off");
  EXPECT_EQ(status_word(State::kBlocked), "blocked");
}

}  // namespace
}  // namespace nav
