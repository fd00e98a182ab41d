#include "perception/virtual_map.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <cmath>
#include <numbers>

#include "config/load_error.h"
#include "perception/virtual_maps.h"
#include "synthetic_scan.h"

namespace perception {
namespace {

using test::kDeg;

TEST(VirtualMap, StartsWithDummiesThatTheFirstMeasurementReplaces) {
  VirtualMap obstacles(MapType::kObstacle, MapConfig{});
  VirtualMap structure(MapType::kStructure, MapConfig{});
  EXPECT_EQ(obstacles.size(), 360);
  EXPECT_EQ(obstacles.measured(), 0);
  EXPECT_DOUBLE_EQ(obstacles.at(0).d_m, 8.0);  // obstacle dummies at the maximum range
  EXPECT_DOUBLE_EQ(structure.at(0).d_m, 0.0);  // structure dummies at 0 m
  obstacles.insert({3.0, 0.0, 0.1});
  structure.insert({3.0, 0.0, 0.1});
  const int ahead = obstacles.bin_of(0.0);
  EXPECT_FALSE(obstacles.at(ahead).dummy);
  EXPECT_FALSE(structure.at(ahead).dummy);
  EXPECT_DOUBLE_EQ(obstacles.at(ahead).z_m, 0.1);  // 2.5D: the height is kept
}

TEST(VirtualMap, ObstacleMapsKeepTheNearestAndStructureMapsTheFarthest) {
  VirtualMap obstacles(MapType::kObstacle, MapConfig{});
  VirtualMap structure(MapType::kStructure, MapConfig{});
  for (const double d : {3.0, 1.5, 2.5}) {
    obstacles.insert({d, 0.0, 0.0});
    structure.insert({d, 0.0, 0.0});
  }
  EXPECT_DOUBLE_EQ(obstacles.at(obstacles.bin_of(0)).d_m, 1.5);
  EXPECT_DOUBLE_EQ(structure.at(structure.bin_of(0)).d_m, 3.0);
}

TEST(VirtualMap, TransformFollowsEquation4AndRebinsWithTheNearerWinning) {
  VirtualMap map(MapType::kObstacle, MapConfig{});
  map.insert({2.0, 0.0, 0.05});
  map.insert({0.0, 1.0, 0.05});
  // The robot turned +90 deg on the spot: what was ahead is now to the right.
  map.transform(pose_shift({0, 0, 0}, {0, 0, std::numbers::pi / 2}));
  const MapPoint& right = map.at(map.bin_of(-std::numbers::pi / 2));
  EXPECT_FALSE(right.dummy);
  EXPECT_NEAR(right.x_m, 0.0, 1e-12);
  EXPECT_NEAR(right.y_m, -2.0, 1e-12);
  EXPECT_EQ(right.transformations, 1);
  EXPECT_NEAR(map.at(map.bin_of(0.0)).x_m, 1.0, 1e-12);  // what was left is now ahead
  EXPECT_TRUE(map.at(map.bin_of(std::numbers::pi / 2)).dummy);
  // Driving 1 m forward brings the point ahead to 0 m and the two points of a
  // bin together: the nearer wins.
  VirtualMap two(MapType::kObstacle, MapConfig{});
  two.insert({3.0, 0.001, 0});
  two.insert({2.0, 0.2, 0});  // 5.7 deg: its own bin
  two.transform(pose_shift({0, 0, 0}, {1.0, 0.2, 0}));  // now both straight-ish ahead
  EXPECT_NEAR(two.at(two.bin_of(0.0)).x_m, 1.0, 1e-12);
}

TEST(VirtualMap, PointsTransformedMoreThanNTimesAreForgottenOnlyWhenObserved) {
  MapConfig c;
  c.max_transformations = 10;
  VirtualMap map(MapType::kObstacle, c);
  const auto seen = [](const MapPoint&) { return true; };
  const auto unseen = [](const MapPoint&) { return false; };
  map.insert({2.0, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) {
    map.transform({0.001, 0, 0});
    map.expire(seen);
  }
  EXPECT_EQ(map.measured(), 1);  // N transformations: kept
  map.transform({0.001, 0, 0});
  map.expire(unseen);
  EXPECT_EQ(map.measured(), 1);  // older, but no scan could see it
  map.expire(seen);
  EXPECT_EQ(map.measured(), 0);
  // Standing still is no transformation: nothing ages (section 4.4).
  map.insert({2.0, 0.0, 0.0});
  for (int i = 0; i < 100; ++i) {
    map.transform({});
    map.expire(seen);
  }
  EXPECT_EQ(map.measured(), 1);
}

TEST(VirtualMap, PointsMovedBeyondTheMapsRangeAreDropped) {
  VirtualMap map(MapType::kObstacle, MapConfig{});  // 8 m
  map.insert({7.99, 0.0, 0.0});
  map.transform({0.005, 0, 0});
  EXPECT_EQ(map.measured(), 1);
  map.transform({0.01, 0, 0});  // 8.005 m
  EXPECT_EQ(map.measured(), 0);
}

TEST(VirtualMap, ApertureAndResolutionAreVariable) {
  MapConfig c;
  c.aperture_rad = 180 * kDeg;
  c.resolution_rad = 0.5 * kDeg;
  VirtualMap map(MapType::kStructure, c);
  EXPECT_EQ(map.size(), 360);
  EXPECT_EQ(map.bin_of(179 * kDeg), -1);  // behind: outside the aperture
  map.insert({-1.0, 0.0, 0.0});
  EXPECT_EQ(map.measured(), 0);
  const drivers::LaserScan scan = map.as_scan(5);
  EXPECT_EQ(scan.ranges_m.size(), 360u);
  EXPECT_NEAR(scan.angle_min_rad, -90 * kDeg + 0.25 * kDeg, 1e-12);
}

config::YamlNode yaml(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / "nodsim_virtual_maps_test.yaml";
  std::ofstream(path) << text;
  return config::YamlNode::load_file(path);
}

TEST(VirtualMaps, ConfigLoadsAndValidates) {
  const VirtualMapsConfig c = load_virtual_maps_config(
      yaml("aperture_deg: 180\nresolution_deg: 0.5\nmax_transformations: 40\ncorridor: {max_height: 0.7}\n"
           "floor: {height_tolerance: 0.03, drop_max_range: 1.2, low_objects: true, low_step_sigmas: 7, min_low_step: 0.01}\nlaser_mount: [0.1, 0, 0.4]\n"
           "expiry: {occlusion_margin: 0.05}\n"));
  EXPECT_NEAR(c.obstacle_map.aperture_rad, 180 * kDeg, 1e-12);
  EXPECT_EQ(c.structure_map.max_transformations, 40);
  EXPECT_DOUBLE_EQ(c.corridor.max_height_m, 0.7);
  EXPECT_DOUBLE_EQ(c.floor.height_tolerance_m, 0.03);
  EXPECT_DOUBLE_EQ(c.floor.drop_max_range_m, 1.2);
  EXPECT_TRUE(c.floor.low_objects);
  EXPECT_DOUBLE_EQ(c.floor.low_step_sigmas, 7.0);
  EXPECT_DOUBLE_EQ(c.floor.min_low_step_m, 0.01);
  EXPECT_DOUBLE_EQ(c.expiry.occlusion_margin_m, 0.05);
  EXPECT_DOUBLE_EQ(c.mount.translation.z(), 0.4);
  try {
    load_virtual_maps_config(yaml("corridor: {max_hieght: 0.7}\n"));
    FAIL() << "unknown field accepted";
  } catch (const config::LoadError& e) {
    EXPECT_EQ(e.field(), "corridor.max_hieght");
    EXPECT_EQ(e.line(), 1);
  }
  EXPECT_THROW(load_virtual_maps_config(yaml("resolution_deg: -1\n")), config::LoadError);
  EXPECT_THROW(load_virtual_maps_config(yaml("expiry: {occlusion_margin: -0.1}\n")), config::LoadError);
  EXPECT_THROW(load_virtual_maps_config(yaml("expiry: {ocluson_margin: 0.1}\n")), config::LoadError);
}

}  // namespace
}  // namespace perception
