// Object extent from what the sensors can and cannot see (issue 13,
// "geometry from visible fragments"): detect_objects with a SensorView, on
// clouds of boxes as the level Pioneer's stereo pair and laser see them
// (synthetic_view.h). Each test first shows what the detector without the
// view makes of the same cloud (the old behaviour), then the new one.
#include <gtest/gtest.h>

#include "perception/object_detector.h"
#include "synthetic_view.h"

namespace perception {
namespace {

using test::view_box;
using test::view_default;
using test::view_scene;

TEST(ObjectExtent, ABoxWhoseLowerPartIsOutOfViewExtendsToTheFloor) {
  // A 0.5 m box 1.5 m ahead: the camera sees it from 0.32 m up, the laser
  // (0.357 m) within that band.
  const auto box = view_box({1.65, 0.0, 0.25}, {0.3, 0.3, 0.5});
  const auto cloud = view_scene({box}, view_default().camera);
  DetectorConfig config;
  config.min_size_m.z() = 0.3;  // a user who wants objects at least 0.3 m tall
  // Old: what is seen is all there is. The fusion keeps no stereo point
  // within 5 cm of a laser point, so the camera's points start at 0.41 m,
  // a cluster of their own: 9 cm, too short for the user (the laser's line
  // is another, 0 m tall).
  EXPECT_TRUE(detect_objects(cloud, config).empty());
  const auto old = detect_objects(cloud, DetectorConfig{});
  ASSERT_EQ(old.size(), 1u);
  EXPECT_NEAR(old[0].max.z() - old[0].min.z(), 0.09, 0.01);

  const auto objects = detect_objects(cloud, config, view_default());
  ASSERT_EQ(objects.size(), 1u);
  const DetectedObject& o = objects[0];
  EXPECT_TRUE(o.cut_bottom);
  EXPECT_TRUE(o.completed_to_floor);
  EXPECT_FALSE(o.cut_top);
  EXPECT_FALSE(o.cut_side);
  EXPECT_FALSE(o.laser_only);
  EXPECT_FALSE(o.height_is_lower_bound);
  EXPECT_TRUE(o.depth_is_lower_bound);  // its top is 2 cm below the camera: only the front is seen
  EXPECT_GT(o.laser_points, 0u);
  EXPECT_GT(o.camera_points, 0u);
  EXPECT_DOUBLE_EQ(o.min.z(), 0.0);
  EXPECT_NEAR(o.max.z(), 0.5, 0.005);
  EXPECT_NEAR(o.visible_min_z, LaserMount{}.translation.z(), 1e-6);
  EXPECT_NEAR(o.visible_max_z, 0.5, 0.005);
  EXPECT_NEAR(o.max.y() - o.min.y(), 0.3, 0.02);
}

TEST(ObjectExtent, NearerThanTheLaserPlanesEdgeTheLaserDecidesBetweenABoxAndAnOverhang) {
  // At 1 m the camera's lower edge (0.39 m) is above the laser's plane.
  const auto box = view_box({1.15, 0.0, 0.225}, {0.3, 0.3, 0.45});
  const auto objects = detect_objects(view_scene({box}, view_default().camera), DetectorConfig{}, view_default());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_TRUE(objects[0].completed_to_floor);  // the laser hit it under the camera's points
  EXPECT_DOUBLE_EQ(objects[0].min.z(), 0.0);
  EXPECT_NEAR(objects[0].max.z(), 0.45, 0.005);
  // A bar at 0.40 .. 0.45 m there: the laser passes under it.
  const auto bar = view_box({1.03, 0.0, 0.425}, {0.06, 0.3, 0.05});
  const auto bars = detect_objects(view_scene({bar}, view_default().camera), DetectorConfig{}, view_default());
  ASSERT_EQ(bars.size(), 1u);
  EXPECT_TRUE(bars[0].cut_bottom);
  EXPECT_FALSE(bars[0].completed_to_floor);
  EXPECT_TRUE(bars[0].height_is_lower_bound);
  EXPECT_EQ(bars[0].laser_points, 0u);
  EXPECT_NEAR(bars[0].min.z(), 0.40, 0.01);
}

TEST(ObjectExtent, TheLasersPartBelowTheCamerasJoinsItAcrossTheGap) {
  // At 0.8 m the camera sees down to 0.42 m, 6 cm above the laser's hits:
  // more than the clustering links, so two clusters, the camera's cut.
  const auto box = view_box({0.95, 0.0, 0.25}, {0.3, 0.3, 0.5});
  const auto cloud = view_scene({box}, view_default().camera);
  // Old: the camera's fragment alone (the laser's line is 0 m tall: no object).
  const auto old = detect_objects(cloud, DetectorConfig{});
  ASSERT_EQ(old.size(), 1u);
  EXPECT_GT(old[0].min.z(), 0.4);
  // The 30 cm face through a 1 cm grid is what the silhouette fit takes for
  // a cylinder (object_detector.h names the limit): boxes only here.
  DetectorConfig boxes;
  boxes.complete_upright_cylinders = false;
  const auto objects = detect_objects(cloud, boxes, view_default());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_GT(objects[0].laser_points, 0u);
  EXPECT_TRUE(objects[0].completed_to_floor);
  EXPECT_DOUBLE_EQ(objects[0].min.z(), 0.0);
  EXPECT_NEAR(objects[0].min.x(), 0.8, 0.01);
}

TEST(ObjectExtent, ABoxCutByTheSideOfTheViewIsFlagged) {
  // At 1.5 m the view ends at y = 0.21 m: a box from y = 0.1 to 0.4 is half out of it.
  const auto cut = view_box({1.65, 0.25, 0.25}, {0.3, 0.3, 0.5});
  const auto inside = view_box({2.65, -0.05, 0.25}, {0.2, 0.2, 0.5});  // well within the view at 2.5 m
  const auto cloud = view_scene({cut, inside}, view_default().camera);
  // Old: two objects, nothing tells the cut one from the whole one.
  ASSERT_EQ(detect_objects(cloud, DetectorConfig{}).size(), 2u);
  const auto objects = detect_objects(cloud, DetectorConfig{}, view_default());
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_TRUE(objects[0].cut_side);
  EXPECT_FALSE(objects[1].cut_side);
  // The laser's outline spans the box's whole front, the camera's only part of it.
  EXPECT_NEAR(objects[0].max.y(), 0.4, 0.03);
  EXPECT_NEAR(objects[1].max.y() - objects[1].min.y(), 0.2, 0.02);
}

TEST(ObjectExtent, AFragmentOfATableTopIsCutOrRejected) {
  // A 1.6 m x 2 m table top at 0.66 .. 0.70 m whose front edge is 1.5 m
  // ahead (no legs): the camera sees its front edge and its underside, 0.8 m
  // deep, across the whole view.
  const auto top = view_box({1.9, 0.0, 0.68}, {0.8, 2.0, 0.04});
  const auto cloud = view_scene({top}, view_default().camera);
  // Old: a 0.8 x 0.7 x 0.04 m object like any other.
  ASSERT_EQ(detect_objects(cloud, DetectorConfig{}).size(), 1u);
  const auto objects = detect_objects(cloud, DetectorConfig{}, view_default());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_TRUE(objects[0].cut_side);  // no target for the tracker
  EXPECT_FALSE(objects[0].completed_to_floor);
  EXPECT_EQ(objects[0].laser_points, 0u);
  // Deeper than max_size in what is seen: rejected outright, with or without the view.
  const auto deep = view_box({2.2, 0.0, 0.68}, {1.4, 2.0, 0.04});
  const auto deep_cloud = view_scene({deep}, view_default().camera);
  EXPECT_TRUE(detect_objects(deep_cloud, DetectorConfig{}).empty());
  EXPECT_TRUE(detect_objects(deep_cloud, DetectorConfig{}, view_default()).empty());
}

TEST(ObjectExtent, ALaserOnlyClusterSpansFloorToTheLaserPlaneWithItsHeightUnknown) {
  // 45 degrees to the left, far outside the camera's 20 degrees.
  const auto box = view_box({1.2, 1.2, 0.25}, {0.3, 0.3, 0.5});
  const auto cloud = view_scene({box}, view_default().camera);
  // Old: a line at the laser's height, too flat for the size range: nothing.
  EXPECT_TRUE(detect_objects(cloud, DetectorConfig{}).empty());
  const auto objects = detect_objects(cloud, DetectorConfig{}, view_default());
  ASSERT_EQ(objects.size(), 1u);
  const DetectedObject& o = objects[0];
  EXPECT_TRUE(o.laser_only);
  EXPECT_EQ(o.camera_points, 0u);
  EXPECT_GT(o.laser_points, 0u);
  EXPECT_TRUE(o.height_is_lower_bound);
  EXPECT_TRUE(o.depth_is_lower_bound);
  EXPECT_FALSE(o.cut_side);
  EXPECT_DOUBLE_EQ(o.min.z(), 0.0);
  EXPECT_NEAR(o.max.z(), LaserMount{}.translation.z(), 1e-6);
  EXPECT_NEAR(o.centroid.x(), 1.1, 0.1);
  EXPECT_NEAR(o.centroid.y(), 1.1, 0.1);
}

TEST(ObjectExtent, ADenselySeenFlatFaceIsNoCylinderAndPclSaysNothing) {
  // Stereo points 3 mm apart on a flat face: no circle within the radius
  // range passes through any three of them. PCL's RANSAC, asked anyway,
  // printed "RANSAC found no model" (and, for exactly collinear points,
  // "Sample points too similar or collinear!") for each such cluster.
  const auto cloud = view_scene({view_box({1.65, 0.0, 0.25}, {0.3, 0.3, 0.5})}, view_default().camera, 0.003);
  testing::internal::CaptureStderr();
  const auto plain = detect_objects(cloud, DetectorConfig{});
  const auto in_view = detect_objects(cloud, DetectorConfig{}, view_default());
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(in_view.size(), 1u);
  EXPECT_FALSE(plain[0].cylinder_fit);
  EXPECT_FALSE(in_view[0].cylinder_fit);
}

TEST(ObjectExtent, TheLaserCrossesABoxButPassesBetweenATablesLegs) {
  // A table's side seen end on: its top (0.46 .. 0.50 m) and two legs 0.66 m
  // apart reach the floor, so its box does; the level laser hits the legs
  // only. A box the laser crosses is covered all along.
  const auto top = view_box({2.2, -0.2, 0.48}, {0.7, 0.2, 0.04});
  const auto near_leg = view_box({1.87, -0.2, 0.23}, {0.04, 0.04, 0.46});
  const auto far_leg = view_box({2.53, -0.2, 0.23}, {0.04, 0.04, 0.46});
  const auto table = detect_objects(view_scene({top, near_leg, far_leg}, view_default().camera), DetectorConfig{},
                                    view_default());
  ASSERT_EQ(table.size(), 1u);
  EXPECT_LE(table[0].min.z(), 0.0);
  EXPECT_GT(table[0].laser_coverage, 0.0);
  EXPECT_LT(table[0].laser_coverage, 0.5);
  const auto box = detect_objects(view_scene({view_box({2.0, 0.0, 0.225}, {0.3, 0.3, 0.45})}, view_default().camera),
                                  DetectorConfig{}, view_default());
  ASSERT_EQ(box.size(), 1u);
  EXPECT_GT(box[0].laser_coverage, 0.8);
  // A bar above the laser's plane does not cross it: no coverage to judge.
  const auto bar = detect_objects(view_scene({view_box({1.5, 0.0, 0.6}, {0.1, 0.4, 0.05})}, view_default().camera),
                                  DetectorConfig{}, view_default());
  ASSERT_EQ(bar.size(), 1u);
  EXPECT_EQ(bar[0].laser_coverage, -1.0);
}

TEST(ObjectExtent, WithoutAViewTheFlagsStayUnset) {
  const auto cloud = view_scene({view_box({1.65, 0.0, 0.25}, {0.3, 0.3, 0.5})}, view_default().camera);
  const auto objects = detect_objects(cloud, DetectorConfig{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].laser_points + objects[0].camera_points, 0u);
  EXPECT_FALSE(objects[0].cut_bottom || objects[0].laser_only || objects[0].completed_to_floor);
}

}  // namespace
}  // namespace perception
