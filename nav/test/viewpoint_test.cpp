#include "nav/viewpoint.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "config/load_error.h"

namespace nav {
namespace {

using drivers::Pose2D;

perception::DetectedObject object(const Eigen::Vector3d& min, const Eigen::Vector3d& max, double closest) {
  perception::DetectedObject o;
  o.min = min;
  o.max = max;
  o.centroid = 0.5 * (min + max);
  o.closest_distance_m = closest;
  o.points = 100;
  return o;
}

TEST(Viewpoint, GoalIsBehindTheObjectFacingTheRobot) {
  // Centroid (1.5, 0.2), depth 0.4: x = 1.5 + 0.4 + 0.6.
  const auto o = object({1.3, 0.0, 0.0}, {1.7, 0.4, 0.6}, 1.3);
  const ViewpointConfig config;
  const Pose2D local = viewpoint_goal_in_robot_frame(o, config);
  EXPECT_NEAR(local.x_m, 2.5, 1e-12);
  EXPECT_NEAR(local.y_m, 0.2, 1e-12);
  EXPECT_NEAR(local.yaw_rad, std::atan2(-0.2, -2.5), 1e-12);

  // Robot at (1, 2) facing +y: robot x is odom +y, robot y is odom -x.
  const Pose2D pose{1.0, 2.0, std::numbers::pi / 2};
  const Pose2D goal = viewpoint_goal(o, pose, config);
  EXPECT_NEAR(goal.x_m, 1.0 - 0.2, 1e-12);
  EXPECT_NEAR(goal.y_m, 2.0 + 2.5, 1e-12);
  // Facing back toward where the robot was.
  EXPECT_NEAR(goal.yaw_rad, std::atan2(pose.y_m - goal.y_m, pose.x_m - goal.x_m), 1e-12);

  ViewpointConfig near;
  near.standoff_m = 0.3;
  EXPECT_NEAR(viewpoint_goal_in_robot_frame(o, near).x_m, 2.2, 1e-12);
}

TEST(Viewpoint, ChoosesTheNearestObjectInTheSizeRange) {
  const ViewpointConfig config;
  std::vector<perception::DetectedObject> objects = {
      object({2.0, -0.2, 0.0}, {2.3, 0.1, 0.5}, 2.0),     // fits, far
      object({0.8, -1.0, 0.0}, {2.5, 1.0, 0.8}, 0.8),     // nearest, but 1.7 m deep: too big
      object({1.2, 0.5, 0.0}, {1.5, 0.8, 0.4}, 1.25),     // fits, nearest of those that fit
      object({0.5, 0.0, 0.0}, {0.52, 0.02, 0.05}, 0.5),   // too small
  };
  EXPECT_FALSE(viewpoint_target_fits(objects[1], config));
  EXPECT_FALSE(viewpoint_target_fits(objects[3], config));
  ASSERT_TRUE(choose_viewpoint_target(objects, config).has_value());
  EXPECT_EQ(*choose_viewpoint_target(objects, config), 2u);
  // Ties go to the earlier object.
  objects[0].closest_distance_m = 1.25;
  EXPECT_EQ(*choose_viewpoint_target(objects, config), 0u);
  // Beyond max_distance nothing is a target.
  ViewpointConfig close;
  close.max_distance_m = 1.0;
  EXPECT_FALSE(choose_viewpoint_target(objects, close).has_value());
  EXPECT_FALSE(choose_viewpoint_target({}, config).has_value());
}

TEST(Viewpoint, ReplansOnlyWhenTheGoalMovesEnough) {
  const ViewpointConfig config;  // 0.25 m, 0.5 rad
  const Pose2D goal{2.0, 1.0, 3.0};
  EXPECT_FALSE(viewpoint_should_replan(goal, {2.1, 1.1, 3.1}, config));
  EXPECT_TRUE(viewpoint_should_replan(goal, {2.3, 1.0, 3.0}, config));
  EXPECT_TRUE(viewpoint_should_replan(goal, {2.0, 1.0, 2.4}, config));
  // Across +-pi the heading barely changed.
  EXPECT_FALSE(viewpoint_should_replan(goal, {2.0, 1.0, -3.0}, config));
}

TEST(Viewpoint, LoadsItsConfig) {
  auto yaml = [](const std::string& text) {
    return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("test.yaml"), "");
  };
  EXPECT_EQ(load_viewpoint_config(yaml("{}")).standoff_m, 0.6);
  const ViewpointConfig c = load_viewpoint_config(yaml("{standoff: 0.8, min_size: [0.1, 0.1, 0.2]}"));
  EXPECT_EQ(c.standoff_m, 0.8);
  EXPECT_EQ(c.min_size_m.z(), 0.2);
  EXPECT_THROW(load_viewpoint_config(yaml("{x0: 0.6}")), config::LoadError);
  EXPECT_THROW(load_viewpoint_config(yaml("{standoff: -1}")), config::LoadError);
  EXPECT_THROW(load_viewpoint_config(yaml("{min_size: [2, 2, 2]}")), config::LoadError);
}

}  // namespace
}  // namespace nav
