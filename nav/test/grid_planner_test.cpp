#include "nav/grid_planner.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "config/load_error.h"
#include "depth_sensor.h"

namespace nav {
namespace {

using drivers::Pose2D;


void add_box(std::vector<Eigen::Vector3f>* cloud, double x0, double x1, double y0, double y1, double z) {
  for (double x = x0; x <= x1 + 1e-9; x += 0.02) {
    for (double y = y0; y <= y1 + 1e-9; y += 0.02) {
      cloud->emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    }
  }
}

void add_ring(std::vector<Eigen::Vector3f>* cloud, double cx, double cy, double radius, double z) {
  for (int i = 0; i < 720; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 720.0;
    cloud->emplace_back(static_cast<float>(cx + radius * std::cos(a)), static_cast<float>(cy + radius * std::sin(a)),
                        static_cast<float>(z));
  }
}

LocalCostmap costmap_of(const std::vector<Eigen::Vector3f>& cloud) {
  LocalCostmap map;
  map.update(cloud, kSensor, {}, 0);
  return map;
}

double length(const std::vector<Pose2D>& path) {
  double l = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    l += std::hypot(path[i].x_m - path[i - 1].x_m, path[i].y_m - path[i - 1].y_m);
  }
  return l;
}

void expect_connected_and_free(const LocalCostmap& map, const std::vector<Pose2D>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_LE(std::hypot(path[i].x_m - path[i - 1].x_m, path[i].y_m - path[i - 1].y_m), 0.05 * std::sqrt(2.0) + 0.04);
  }
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    EXPECT_LT(map.cost_at(path[i].x_m, path[i].y_m), kCostInscribed) << i;
  }
}

TEST(GridPlanner, StraightPathInFreeSpace) {
  const LocalCostmap map = costmap_of({});
  GridPlanner planner;
  const auto path = planner.plan(map, {0.0, 0.0, 0.0}, {1.5, 0.0, 0.3});
  ASSERT_GE(path.size(), 2u);
  EXPECT_DOUBLE_EQ(path.front().x_m, 0.0);
  EXPECT_DOUBLE_EQ(path.back().x_m, 1.5);
  EXPECT_DOUBLE_EQ(path.back().yaw_rad, 0.3);
  EXPECT_NEAR(length(path), 1.5, 0.06);
  for (const Pose2D& p : path) EXPECT_NEAR(p.y_m, 0.0, 0.03);
  expect_connected_and_free(map, path);
  EXPECT_FALSE(planner.last_goal_clamped());
}

TEST(GridPlanner, FindsAPathAroundAWall) {
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, 1.0, 1.04, -1.0, 1.0, 0.1);  // a wall across, 2 m wide
  const LocalCostmap map = costmap_of(cloud);
  GridPlanner planner;
  const auto path = planner.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_FALSE(path.empty());
  expect_connected_and_free(map, path);
  // Around an end of the wall: past |y| = 1 + the base's inscribed radius.
  double max_abs_y = 0.0;
  for (const Pose2D& p : path) max_abs_y = std::max(max_abs_y, std::fabs(p.y_m));
  EXPECT_GT(max_abs_y, 1.19);
  EXPECT_GT(length(path), 2.0 * std::hypot(1.0, 1.2));
  EXPECT_LT(length(path), 2.0 * std::hypot(1.0, 1.2) + 0.8);
}

TEST(GridPlanner, ReportsNoPathThroughAClosedRing) {
  std::vector<Eigen::Vector3f> cloud;
  add_ring(&cloud, 0.0, 0.0, 1.0, 0.1);
  const LocalCostmap map = costmap_of(cloud);
  GridPlanner planner;
  EXPECT_TRUE(planner.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}).empty());
  EXPECT_TRUE(planner.plan(map, {0.0, 0.0, 0.0}, {10.0, 3.0, 0.0}).empty());  // clamped, still outside
  EXPECT_FALSE(planner.plan(map, {0.0, 0.0, 0.0}, {0.5, 0.3, 0.0}).empty());  // inside is fine
  // An upper-band ring blocks as well (the mast would hit it).
  std::vector<Eigen::Vector3f> upper;
  add_ring(&upper, 0.0, 0.0, 1.0, 0.4);
  EXPECT_TRUE(planner.plan(costmap_of(upper), {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}).empty());
}

TEST(GridPlanner, GapsNarrowerThanTheInscribedCircleAreClosed) {
  // Two walls leaving a gap; the base's inscribed circle is 0.38 m wide.
  auto plan_through = [](double gap) {
    std::vector<Eigen::Vector3f> cloud;
    add_box(&cloud, 1.0, 1.04, gap / 2, 2.9, 0.1);
    add_box(&cloud, 1.0, 1.04, -2.9, -gap / 2, 0.1);
    GridPlanner planner;
    return planner.plan(costmap_of(cloud), {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  };
  EXPECT_TRUE(plan_through(0.30).empty());
  EXPECT_FALSE(plan_through(0.60).empty());
}

TEST(GridPlanner, ClampsAGoalOutsideTheWindowAlongTheLine) {
  const LocalCostmap map = costmap_of({});
  GridPlanner planner;
  const auto path = planner.plan(map, {0.0, 0.0, 0.0}, {10.0, 5.0, 1.0});
  ASSERT_FALSE(path.empty());
  EXPECT_TRUE(planner.last_goal_clamped());
  // The window is [-3, 3]; one cell in: x = 2.95, on the line y = x / 2.
  EXPECT_NEAR(path.back().x_m, 2.95, 1e-9);
  EXPECT_NEAR(path.back().y_m, 1.475, 1e-9);
  EXPECT_DOUBLE_EQ(path.back().yaw_rad, 1.0);
  // A blocked clamped point moves back toward the robot.
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, 2.8, 2.84, -1.0, 1.0, 0.1);
  const LocalCostmap walled = costmap_of(cloud);
  Pose2D clamped;
  ASSERT_TRUE(clamp_goal_to_window(walled, {0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}, &clamped));
  EXPECT_LT(clamped.x_m, 2.66);  // the first free cell in front of the wall's band
  EXPECT_GT(clamped.x_m, 2.55);
  EXPECT_DOUBLE_EQ(clamped.y_m, 0.0);
  EXPECT_LT(walled.cost_at(clamped.x_m, clamped.y_m), kCostInscribed);
}

TEST(GridPlanner, BlockedGoalOrStartOutsideHasNoPath) {
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, 1.0, 1.2, -0.2, 0.2, 0.1);
  const LocalCostmap map = costmap_of(cloud);
  GridPlanner planner;
  EXPECT_TRUE(planner.plan(map, {0.0, 0.0, 0.0}, {1.1, 0.0, 0.0}).empty());
  EXPECT_TRUE(planner.plan(map, {0.0, 0.0, 0.0}, {1.35, 0.0, 0.0}).empty());  // within the inscribed band
  EXPECT_TRUE(planner.plan(map, {5.0, 0.0, 0.0}, {1.0, 1.0, 0.0}).empty());
}

TEST(GridPlanner, EscapesFromAStartInsideTheInflatedBand) {
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, -1.0, 1.0, 0.3, 0.34, 0.1);  // a wall 0.13 m beside the robot at y = 0.17
  const LocalCostmap map = costmap_of(cloud);
  ASSERT_GE(map.cost_at(0.0, 0.17), kCostInscribed);
  GridPlanner planner;
  const auto path = planner.plan(map, {0.0, 0.17, 0.0}, {0.0, -1.0, 0.0});
  ASSERT_FALSE(path.empty());
  for (std::size_t i = 1; i < path.size(); ++i) EXPECT_LT(path[i].y_m, path[i - 1].y_m + 1e-9);
}

TEST(GridPlanner, IsDeterministic) {
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, 1.0, 1.04, -1.0, 1.0, 0.1);  // symmetric: both ends of the wall tie
  const LocalCostmap map = costmap_of(cloud);
  GridPlanner a;
  GridPlanner b;
  const auto p1 = a.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  const auto p2 = a.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  const auto p3 = b.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_EQ(p1.size(), p2.size());
  ASSERT_EQ(p1.size(), p3.size());
  for (std::size_t i = 0; i < p1.size(); ++i) {
    EXPECT_EQ(p1[i].x_m, p2[i].x_m);
    EXPECT_EQ(p1[i].y_m, p3[i].y_m);
  }
}

TEST(GridPlanner, KeepsAwayFromObstaclesWhenThereIsRoom) {
  // A post just off the straight line: with the inflation cost the path
  // gives it more room than the blocked band alone requires.
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, 1.0, 1.04, 0.22, 0.26, 0.1);
  const LocalCostmap map = costmap_of(cloud);
  GridPlannerConfig no_cost;
  no_cost.inflation_cost_weight = 0.0;
  GridPlanner weighted;
  GridPlanner plain(no_cost);
  auto max_cost = [&](const std::vector<Pose2D>& path) {
    int m = 0;
    for (const Pose2D& p : path) m = std::max(m, static_cast<int>(map.cost_at(p.x_m, p.y_m)));
    return m;
  };
  const auto a = weighted.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  const auto b = plain.plan(map, {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_LE(max_cost(a), max_cost(b));
}

TEST(GridPlanner, LoadsItsConfig) {
  auto yaml = [](const std::string& text) {
    return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("test.yaml"), "");
  };
  EXPECT_EQ(load_grid_planner_config(yaml("{}")).inflation_cost_weight, 3.0);
  EXPECT_EQ(load_grid_planner_config(yaml("{inflation_cost_weight: 1.5}")).inflation_cost_weight, 1.5);
  EXPECT_THROW(load_grid_planner_config(yaml("{weight: 1}")), config::LoadError);
  EXPECT_THROW(load_grid_planner_config(yaml("{escape_cost_factor: 0.5}")), config::LoadError);
}

}  // namespace
}  // namespace nav
