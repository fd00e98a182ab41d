#include "nav/dwa_planner.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "config/load_error.h"
#include "depth_sensor.h"

namespace nav {
namespace {

using drivers::Pose2D;
using drivers::TimeNs;
using Status = DwaResult::Status;

constexpr TimeNs kPeriod = 100 * drivers::kNsPerMillisecond;  // controller period

// Obstacle points in odom; the robot sees all of them (no occlusion).
using World = std::vector<Eigen::Vector3d>;

void add_box(World* world, double x0, double x1, double y0, double y1, double z0, double z1) {
  for (double x = x0; x <= x1 + 1e-9; x += 0.02) {
    for (double y = y0; y <= y1 + 1e-9; y += 0.02) {
      for (double z = z0; z <= z1 + 1e-9; z += 0.05) world->emplace_back(x, y, z);
    }
  }
}

void add_ring(World* world, double radius, double z) {
  for (int i = 0; i < 720; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 720.0;
    world->emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
}

std::vector<Eigen::Vector3f> seen_from(const World& world, const Pose2D& pose) {
  std::vector<Eigen::Vector3f> cloud;
  for (const auto& p : world) {
    const Eigen::Vector2d q = drivers::apply_inverse(pose, {p.x(), p.y()});
    cloud.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(p.z()));
  }
  return cloud;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct DriveLog {
  std::vector<DwaResult> results;
  std::vector<Pose2D> poses;  // before each call
  Pose2D final_pose;
  Status final_status = Status::kDriving;
  double v = 0.0;
  double w = 0.0;
};

// Closed loop with a perfect base: the costmap updated at 5 Hz, the planner
// called at 10 Hz, each command applied exactly for one period. Stops at the
// first kReached / kUnreachable. Checks the acceleration limits on the way.
DriveLog drive(const World& world, Pose2D pose, const Pose2D& goal, double max_time_s, const DwaConfig& config = {}) {
  LocalCostmap map;
  DwaPlanner dwa(config);
  DriveLog run;
  double v = 0.0;
  double w = 0.0;
  const auto steps = static_cast<int>(max_time_s / 0.1);
  for (int k = 0; k <= steps; ++k) {
    const TimeNs now = k * kPeriod;
    if (map.update_due(now)) map.update(seen_from(world, pose), kSensor, pose, now);
    const DwaResult r = dwa.compute(map, pose, v, w, goal, now);
    EXPECT_LE(std::fabs(r.command.linear_mps - v), config.acc_lim_x_mps2 * 0.1 + 1e-9) << "t " << now;
    EXPECT_LE(std::fabs(r.command.angular_radps - w), config.acc_lim_th_radps2 * 0.1 + 1e-9) << "t " << now;
    EXPECT_LE(r.command.linear_mps, config.max_vel_x_mps + 1e-12);
    EXPECT_GE(r.command.linear_mps, 0.0);
    EXPECT_LE(std::fabs(r.command.angular_radps), config.max_rotational_vel_radps + 1e-12);
    EXPECT_EQ(r.command.stamp_ns, now);
    run.results.push_back(r);
    run.poses.push_back(pose);
    run.final_status = r.status;
    if (r.status != Status::kDriving) break;
    v = r.command.linear_mps;
    w = r.command.angular_radps;
    for (int i = 0; i < 10; ++i) {  // exact arcs, 10 ms each
      const double h = 0.01;
      if (std::fabs(w) > 1e-9) {
        pose.x_m += v / w * (std::sin(pose.yaw_rad + w * h) - std::sin(pose.yaw_rad));
        pose.y_m -= v / w * (std::cos(pose.yaw_rad + w * h) - std::cos(pose.yaw_rad));
      } else {
        pose.x_m += v * h * std::cos(pose.yaw_rad);
        pose.y_m += v * h * std::sin(pose.yaw_rad);
      }
      pose.yaw_rad = wrap(pose.yaw_rad + w * h);
    }
  }
  run.final_pose = pose;
  run.v = v;
  run.w = w;
  return run;
}

TEST(DwaPlanner, DrivesTowardAFreeGoalAndStopsThereWithItsHeading) {
  const Pose2D goal{1.5, 0.4, std::numbers::pi / 2};
  const DriveLog run = drive({}, {0.0, 0.0, 0.0}, goal, 30.0);
  ASSERT_EQ(run.final_status, Status::kReached);
  EXPECT_LE(std::hypot(run.final_pose.x_m - goal.x_m, run.final_pose.y_m - goal.y_m), 0.10);
  EXPECT_LE(std::fabs(wrap(run.final_pose.yaw_rad - goal.yaw_rad)), 0.2);
  EXPECT_LT(run.results.size(), 150u);  // ~8 s of driving at 0.2 m/s, plus the turn
  // Forward progress from the first period, at full speed most of the way.
  ASSERT_GT(run.results.size(), 20u);
  EXPECT_GE(run.results[0].command.linear_mps, 0.1);
  EXPECT_EQ(run.results[0].sampled, 400u);
  EXPECT_EQ(run.results[0].admissible, 400u);
  int fast = 0;
  for (const auto& r : run.results) fast += r.command.linear_mps > 0.19 ? 1 : 0;
  EXPECT_GT(fast, 30);
  double last_distance = 1e9;
  for (std::size_t i = 0; i < 30; ++i) {
    const double d = std::hypot(run.poses[i].x_m - goal.x_m, run.poses[i].y_m - goal.y_m);
    EXPECT_LT(d, last_distance);
    last_distance = d;
  }
}

TEST(DwaPlanner, StopsWithinTheAccelerationLimitsOnceReached) {
  LocalCostmap map;
  map.update({}, kSensor, {}, 0);
  DwaPlanner dwa;
  const Pose2D goal{0.05, 0.0, 0.1};
  // At the goal but still turning: braking takes two periods.
  DwaResult r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.0, 0.4, goal, 0);
  EXPECT_EQ(r.status, Status::kReached);
  EXPECT_DOUBLE_EQ(r.command.linear_mps, 0.0);
  EXPECT_NEAR(r.command.angular_radps, 0.08, 1e-12);
  r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.0, 0.08, goal, kPeriod);
  EXPECT_EQ(r.status, Status::kReached);
  EXPECT_DOUBLE_EQ(r.command.angular_radps, 0.0);
  r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.0, 0.0, goal, 2 * kPeriod);
  EXPECT_EQ(r.status, Status::kReached);
  EXPECT_DOUBLE_EQ(r.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(r.command.angular_radps, 0.0);
}

TEST(DwaPlanner, AvoidsAnObstacleInBetween) {
  World world;
  add_box(&world, 0.7, 0.9, -0.3, 0.3, 0.05, 0.3);
  LocalCostmap truth;  // every obstacle cell, for the collision check
  truth.update(seen_from(world, {}), kSensor, {}, 0);
  const Pose2D goal{2.0, 0.0, 0.0};
  const DriveLog run = drive(world, {0.0, 0.0, 0.0}, goal, 40.0);
  ASSERT_EQ(run.final_status, Status::kReached);
  double max_abs_y = 0.0;
  for (const Pose2D& p : run.poses) {
    EXPECT_FALSE(truth.footprint_in_collision(p)) << p.x_m << " " << p.y_m << " " << p.yaw_rad;
    if (p.x_m > 0.6 && p.x_m < 1.0) max_abs_y = std::max(max_abs_y, std::fabs(p.y_m));
  }
  EXPECT_GT(max_abs_y, 0.3 + 0.19);  // went round it
  EXPECT_LE(std::hypot(run.final_pose.x_m - goal.x_m, run.final_pose.y_m - goal.y_m), 0.10);
}

TEST(DwaPlanner, PassesUnderATableTopTheBaseClears) {
  // Second paper, section 4 and Figure 5: a table top at 0.45 m (only the
  // mast can hit it) and a low wall leave a passage narrower than the base;
  // the base may run under the table top, the mast may not.
  World world;
  // Cells: table top from y = 0.05, wall up to y = -0.30: 0.35 m between
  // them, the base is 0.38 m wide, the mast 0.20 m.
  add_box(&world, 0.6, 1.4, 0.06, 0.8, 0.45, 0.45);     // table top at 0.45 m
  add_box(&world, 0.6, 1.4, -0.34, -0.31, 0.05, 0.3);   // low wall
  add_box(&world, 0.6, 0.64, 0.8, 2.9, 0.05, 0.3);      // walls closing the rest, so that
  add_box(&world, 0.6, 0.64, -2.9, -0.34, 0.05, 0.3);   // the passage is the only way
  LocalCostmap truth;
  truth.update(seen_from(world, {}), kSensor, {}, 0);
  // The same obstacles projected for the base's footprint (no layers).
  LocalCostmapConfig flat;
  flat.layers = {{0.03, 0.60, pioneer_footprint_layers()[0].footprint}};
  LocalCostmap flattened(flat);
  flattened.update(seen_from(world, {}), kSensor, {}, 0);
  EXPECT_TRUE(flattened.footprint_in_collision({1.0, -0.075, 0.0}));
  EXPECT_FALSE(truth.footprint_in_collision({1.0, -0.075, 0.0}));

  const DriveLog run = drive(world, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 40.0);
  ASSERT_EQ(run.final_status, Status::kReached);
  int under = 0;
  for (const Pose2D& p : run.poses) {
    EXPECT_FALSE(truth.footprint_in_collision(p)) << p.x_m << " " << p.y_m << " " << p.yaw_rad;
    under += flattened.footprint_in_collision(p) ? 1 : 0;
  }
  EXPECT_GT(under, 5);  // part of the way with the base under the table top
}

TEST(DwaPlanner, ReportsUnreachableInsideAClosedRing) {
  World world;
  add_ring(&world, 1.0, 0.1);
  LocalCostmap map;
  map.update(seen_from(world, {}), kSensor, {}, 0);
  DwaPlanner dwa;
  DwaResult r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.0, 0.0, {2.0, 0.0, 0.0}, 0);
  EXPECT_EQ(r.status, Status::kUnreachable);
  EXPECT_DOUBLE_EQ(r.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(r.command.angular_radps, 0.0);
  EXPECT_TRUE(dwa.global_path().empty());
  // Moving: it brakes within the limits.
  r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.2, 0.5, {2.0, 0.0, 0.0}, kPeriod);
  EXPECT_EQ(r.status, Status::kUnreachable);
  EXPECT_DOUBLE_EQ(r.command.linear_mps, 0.0);
  EXPECT_NEAR(r.command.angular_radps, 0.18, 1e-12);
  // Closed loop: it never leaves.
  const DriveLog run = drive(world, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 5.0);
  EXPECT_EQ(run.final_status, Status::kUnreachable);
  EXPECT_EQ(run.results.size(), 1u);
}

TEST(DwaPlanner, ReportsUnreachableWhenBoxedInForTheTimeout) {
  // A corridor just wider than the base, closed ahead: the path leads back
  // out, but the robot can neither turn nor drive forward.
  World world;
  add_box(&world, -1.5, 0.39, 0.22, 0.26, 0.1, 0.1);
  add_box(&world, -1.5, 0.39, -0.26, -0.22, 0.1, 0.1);
  add_box(&world, 0.35, 0.39, -0.26, 0.26, 0.1, 0.1);
  LocalCostmap map;
  map.update(seen_from(world, {}), kSensor, {}, 0);
  ASSERT_FALSE(map.footprint_in_collision({}));
  DwaPlanner dwa;
  const Pose2D goal{2.0, 0.0, 0.0};
  for (int k = 0; k <= 31; ++k) {
    const DwaResult r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.0, 0.0, goal, k * kPeriod);
    ASSERT_FALSE(dwa.global_path().empty());
    EXPECT_EQ(r.admissible, 0u) << k;
    EXPECT_GE(r.sampled, 400u);
    EXPECT_DOUBLE_EQ(r.command.linear_mps, 0.0);
    EXPECT_DOUBLE_EQ(r.command.angular_radps, 0.0);
    EXPECT_EQ(r.status, k < 30 ? Status::kDriving : Status::kUnreachable) << k;
  }
}

TEST(DwaPlanner, TurnsInPlaceTowardAGoalBehind) {
  LocalCostmap map;
  map.update({}, kSensor, {}, 0);
  DwaPlanner dwa;
  const Pose2D goal{-1.5, 0.0, std::numbers::pi};
  double v = 0.0;
  double w = 0.0;
  double yaw = 0.0;
  for (int k = 0; k < 40; ++k) {
    const DwaResult r = dwa.compute(map, {0.0, 0.0, yaw}, v, w, goal, k * kPeriod);
    ASSERT_EQ(r.status, Status::kDriving);
    if (k == 0) {
      EXPECT_EQ(r.sampled, 1u);
      EXPECT_DOUBLE_EQ(r.command.linear_mps, 0.0);
      EXPECT_NEAR(std::fabs(r.command.angular_radps), 0.32, 1e-12);  // acceleration-limited from rest
    }
    if (r.command.linear_mps > 0.0) {
      EXPECT_LT(std::fabs(wrap(std::numbers::pi - yaw)), 0.3 + 0.1);  // turned before driving
      return;
    }
    if (k > 0 && std::fabs(wrap(std::numbers::pi - yaw)) > 0.4) {
      EXPECT_GE(std::fabs(r.command.angular_radps), 0.4 - 1e-12);  // min_in_place_rotational_vel
    }
    v = r.command.linear_mps;
    w = r.command.angular_radps;
    yaw = wrap(yaw + w * 0.1);
  }
  FAIL() << "never drove off";
}

TEST(DwaPlanner, ReachesAGoalOutsideTheWindow) {
  // 5 m ahead, the window reaches 3 m: the goal is clamped to the window's
  // edge and the rolling window brings it in.
  const DriveLog run = drive({}, {0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}, 40.0);
  EXPECT_EQ(run.final_status, Status::kReached);
  EXPECT_NEAR(run.final_pose.x_m, 5.0, 0.1);
}

TEST(DwaPlanner, IsDeterministic) {
  World world;
  add_box(&world, 0.7, 0.9, -0.3, 0.3, 0.05, 0.3);
  const DriveLog a = drive(world, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 10.0);
  const DriveLog b = drive(world, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, 10.0);
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(a.results[i].command.linear_mps, b.results[i].command.linear_mps);
    EXPECT_EQ(a.results[i].command.angular_radps, b.results[i].command.angular_radps);
  }
}

TEST(DwaPlanner, ReachesGoalsPastBoxesOfManySizes) {
  // Boxes across the way, off-centre to both sides, small to 1 m wide; goals
  // with and without a final turn. Every run reaches the goal without a
  // collision.
  for (const double by : {-0.3, 0.0, 0.15}) {
    for (const double half_width : {0.15, 0.5}) {
      for (const double goal_yaw : {0.0, 1.5}) {
        World world;
        add_box(&world, 0.805, 1.005, by - half_width + 0.005, by + half_width + 0.005, 0.05, 0.3);
        LocalCostmap truth;
        truth.update(seen_from(world, {}), kSensor, {}, 0);
        const Pose2D goal{2.2, 0.1, goal_yaw};
        const DriveLog run = drive(world, {0.0, 0.0, 0.0}, goal, 60.0);
        EXPECT_EQ(run.final_status, Status::kReached) << by << " " << half_width << " " << goal_yaw;
        for (const Pose2D& p : run.poses) EXPECT_FALSE(truth.footprint_in_collision(p));
      }
    }
  }
}

TEST(DwaPlanner, LoadsItsConfig) {
  auto yaml = [](const std::string& text) {
    return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("test.yaml"), "");
  };
  const DwaConfig d = load_dwa_config(yaml("{}"));
  EXPECT_EQ(d.max_vel_x_mps, 0.2);
  EXPECT_EQ(d.min_vel_x_mps, 0.1);
  EXPECT_EQ(d.max_rotational_vel_radps, 1.0);
  EXPECT_EQ(d.min_in_place_rotational_vel_radps, 0.4);
  EXPECT_EQ(d.acc_lim_x_mps2, 2.5);
  EXPECT_EQ(d.acc_lim_th_radps2, 3.2);
  EXPECT_EQ(d.vx_samples, 20);
  const DwaConfig c = load_dwa_config(yaml("{max_vel_x: 0.3, vth_samples: 11, planner: {inflation_cost_weight: 0}}"));
  EXPECT_EQ(c.max_vel_x_mps, 0.3);
  EXPECT_EQ(c.vth_samples, 11);
  EXPECT_EQ(c.planner.inflation_cost_weight, 0.0);
  EXPECT_THROW(load_dwa_config(yaml("{holonomic_robot: true}")), config::LoadError);
  EXPECT_THROW(load_dwa_config(yaml("{min_vel_x: 0.5}")), config::LoadError);
  EXPECT_THROW(load_dwa_config(yaml("{vx_samples: 0}")), config::LoadError);
  DwaConfig bad;
  bad.sim_time_s = 0.0;
  EXPECT_THROW(DwaPlanner{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace nav

