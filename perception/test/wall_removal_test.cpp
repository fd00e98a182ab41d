// Walls out of the detector's cloud (object_detector.h, "Walls go first";
// src/wall_removal.h): an object against a wall is an object of its own,
// and a straight line of objects with gaps the laser sees through is not a
// wall. Each test shows the detector without the removal first.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <memory>
#include <string>

#include "config/load_error.h"
#include "perception/object_detector.h"
#include "synthetic_view.h"

namespace perception {
namespace {

using test::view_box;
using test::view_default;
using test::view_scene;

DetectorConfig without_walls_removed() {
  DetectorConfig c;
  c.remove_walls = false;
  return c;
}

DetectorConfig walls_removed() {
  DetectorConfig c;
  c.remove_walls = true;
  return c;
}

// With and without the removal, the same objects (at least two), with the
// same laser points, front and width: nothing was taken for a wall.
void expect_no_wall_found(const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  const auto kept = detect_objects(cloud, without_walls_removed(), view_default());
  const auto objects = detect_objects(cloud, walls_removed(), view_default());
  ASSERT_EQ(objects.size(), kept.size());
  ASSERT_GE(objects.size(), 2u);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    EXPECT_EQ(objects[i].laser_points, kept[i].laser_points);
    EXPECT_NEAR(objects[i].min.x(), kept[i].min.x(), 1e-6);
    EXPECT_NEAR(objects[i].max.y() - objects[i].min.y(), kept[i].max.y() - kept[i].min.y(), 1e-6);
  }
}

TEST(WallRemoval, ABoxAgainstAWallIsAnObjectOfItsOwn) {
  // A 0.35 m box, 0.45 m tall, its back against a wall 2.2 m ahead: its top
  // face, below the camera, runs into the wall's points.
  const auto wall = view_box({2.25, 0.0, 1.25}, {0.1, 4.0, 2.5});
  const auto box = view_box({2.025, 0.0, 0.225}, {0.35, 0.35, 0.45});
  const auto cloud = view_scene({wall, box}, view_default().camera);
  EXPECT_TRUE(detect_objects(cloud, without_walls_removed(), view_default()).empty());  // one cluster, 4 m wide

  const auto objects = detect_objects(cloud, walls_removed(), view_default());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_NEAR(objects[0].min.x(), 1.85, 0.02);
  EXPECT_LE(objects[0].max.x(), 2.2);
  EXPECT_GT(objects[0].max.x(), 2.05);  // the top face, less the band at the wall
  EXPECT_NEAR(objects[0].min.y(), -0.175, 0.02);
  EXPECT_NEAR(objects[0].max.y(), 0.175, 0.02);
}

TEST(WallRemoval, CollinearFacesWithAGapTheLaserSeesThroughAreNoWall) {
  // Two 0.6 m boxes side by side, 0.5 m apart, fronts on one line 1.5 m
  // ahead: 1.7 m of laser points on a line, but the laser sees through the gap.
  const auto left = view_box({1.8, 0.55, 0.3}, {0.6, 0.6, 0.6});
  const auto right = view_box({1.8, -0.55, 0.3}, {0.6, 0.6, 0.6});
  const auto back = view_box({4.0, 0.0, 1.25}, {0.1, 6.0, 2.5});  // what the laser sees through the gap
  expect_no_wall_found(view_scene({left, right, back}, view_default().camera));
}

TEST(WallRemoval, AThinPostBeforeAGapTheLaserSeesNothingThroughDoesNotJoinAWall) {
  // Two 0.3 m boxes, fronts on one line 2 m ahead and 1 m apart, nothing
  // behind them (the beams through the gap have no return), and a 4 cm post
  // in front of the gap, as a table's leg stands beside a box: 1.6 m along
  // the line, but the post hides 4 cm of the gap, not the gap.
  const auto left = view_box({2.15, 0.65, 0.25}, {0.3, 0.3, 0.5});
  const auto right = view_box({2.15, -0.65, 0.25}, {0.3, 0.3, 0.5});
  const auto post = view_box({1.7, 0.0, 0.25}, {0.04, 0.04, 0.5});
  expect_no_wall_found(view_scene({left, right, post}, view_default().camera));
}

TEST(WallRemoval, AWallHiddenInTheMiddleByTheBoxAgainstItIsStillAWall) {
  // As above with a 1.6 m wall: the pieces the laser sees beside the box
  // are 0.6 m each, shorter than min_length; the box hides the stretch
  // between them all along, so they are one wall.
  const auto wall = view_box({2.25, 0.0, 1.25}, {0.1, 1.6, 2.5});
  const auto box = view_box({2.025, 0.0, 0.225}, {0.35, 0.35, 0.45});
  const auto cloud = view_scene({wall, box}, view_default().camera);
  EXPECT_TRUE(detect_objects(cloud, without_walls_removed(), view_default()).empty());
  const auto objects = detect_objects(cloud, walls_removed(), view_default());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_NEAR(objects[0].min.y(), -0.175, 0.02);
  EXPECT_NEAR(objects[0].max.y(), 0.175, 0.02);
}

config::YamlNode wall_yaml(const std::string& text) {
  return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("detector.yaml"), "detector");
}

TEST(WallRemoval, ConfigRejectsABadWall) {
  EXPECT_THROW(load_detector_config(wall_yaml("{wall_min_length: 0}")), config::LoadError);
  EXPECT_THROW(load_detector_config(wall_yaml("{max_walls: -1}")), config::LoadError);
  EXPECT_TRUE(load_detector_config(wall_yaml("{remove_walls: true}")).remove_walls);
}

TEST(ObjectOutline, ItsPointsLieOnTheClusterAndSpanItsBox) {
  // The outline is what the tracker turns into other frames (a box's corners
  // are not on the object when it is turned): every outline point is a
  // cluster point, and together they reach the box's every side.
  const auto cloud = view_scene({view_box({1.65, 0.2, 0.225}, {0.3, 0.4, 0.45})}, view_default().camera);
  const auto objects = detect_objects(cloud, DetectorConfig{}, view_default());
  ASSERT_EQ(objects.size(), 1u);
  const DetectedObject& o = objects[0];
  ASSERT_EQ(o.outline.size(), 2u * DetectedObject::kOutlineDirections);
  Eigen::Vector2d lo = o.outline[0], hi = o.outline[0];
  for (const Eigen::Vector2d& q : o.outline) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    EXPECT_GE(q.x(), 1.5 - 1e-6);
    EXPECT_LE(q.x(), 1.8 + 1e-6);
    EXPECT_GE(q.y(), 0.0 - 1e-6);
    EXPECT_LE(q.y(), 0.4 + 1e-6);
  }
  EXPECT_NEAR(lo.x(), o.min.x(), 1e-6);
  EXPECT_NEAR(hi.x(), o.max.x(), 1e-6);
  EXPECT_NEAR(lo.y(), o.min.y(), 1e-6);
  EXPECT_NEAR(hi.y(), o.max.y(), 1e-6);
}

}  // namespace
}  // namespace perception
