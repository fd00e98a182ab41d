// Algorithm 2 of the second paper (section 3.3) on clouds built in code:
// floor removal, clustering, the size range, and the completion of upright
// cylinders seen from one side.
#include "perception/object_detector.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "test_noise.h"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "config/load_error.h"

namespace perception {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

using test::Noise;

void add(Cloud* c, double x, double y, double z) {
  pcl::PointXYZRGB p;
  p.x = static_cast<float>(x), p.y = static_cast<float>(y), p.z = static_cast<float>(z);
  c->push_back(p);
}

// The surface of an axis-aligned box resting on the floor, sampled at random
// (as k accumulated views from around it would). Returns how many points are
// above the 2 cm the floor removal takes.
std::size_t add_box(Cloud* c, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, int n, Noise* noise) {
  std::size_t above = 0;
  const Eigen::Vector3d lo = centre - size / 2;
  for (int i = 0; i < n; ++i) {
    const double u = noise->uniform(), v = noise->uniform(), w = noise->uniform();  // in this order on every compiler
    Eigen::Vector3d p = lo + Eigen::Vector3d(u, v, w).cwiseProduct(size);
    const int face = static_cast<int>(noise->uniform() * 5);  // 4 sides and the top
    if (face < 4) p[face / 2] = lo[face / 2] + (face % 2) * size[face / 2];
    else p.z() = lo.z() + size.z();
    add(c, p.x(), p.y(), p.z());
    above += p.z() > 0.02;
  }
  return above;
}

// A floor patch at height z with +-noise.
void add_floor(Cloud* c, double x0, double x1, double y0, double y1, double z, double step, double noise_m, Noise* noise) {
  for (double x = x0; x <= x1; x += step)
    for (double y = y0; y <= y1; y += step) add(c, x, y, z + noise->symmetric(noise_m));
}

// The near half of an upright cylinder as a sensor at the origin sees it:
// points from -80 to 80 degrees either side of the direction to the robot.
void add_half_cylinder(Cloud* c, const Eigen::Vector2d& centre, double radius, double height, int n, double sigma,
                       Noise* noise) {
  const double towards = std::atan2(-centre.y(), -centre.x());
  for (int i = 0; i < n; ++i) {
    const double a = towards + noise->symmetric(80.0 * std::numbers::pi / 180.0);
    const double r = radius + noise->gaussian(sigma);
    add(c, centre.x() + r * std::cos(a), centre.y() + r * std::sin(a), 0.025 + noise->uniform() * (height - 0.025));
  }
}

DetectorConfig no_completion() {
  DetectorConfig c;
  c.complete_upright_cylinders = false;
  return c;
}

TEST(ObjectDetector, FindsTwoSeparateBoxesWithTheirCentroidsAndSizesNearestFirst) {
  Noise noise(1);
  Cloud cloud;
  add_floor(&cloud, 0.5, 3.0, -1.5, 1.5, 0.0, 0.02, 0.004, &noise);
  const std::size_t far_points = add_box(&cloud, {2.0, -0.6, 0.15}, {0.2, 0.3, 0.3}, 3000, &noise);
  const std::size_t near_points = add_box(&cloud, {1.2, 0.5, 0.1}, {0.1, 0.1, 0.2}, 1500, &noise);
  const auto objects = detect_objects(cloud, no_completion());
  ASSERT_EQ(objects.size(), 2u);
  const DetectedObject& near = objects[0];
  const DetectedObject& far = objects[1];
  EXPECT_LT(near.closest_distance_m, far.closest_distance_m);
  // The nearest point of the near box: its corner (1.15, 0.45) in the plane.
  EXPECT_NEAR(near.closest_distance_m, std::hypot(1.15, 0.45), 0.01);
  EXPECT_EQ(near.points, near_points);  // all of them above the floor's 2 cm
  EXPECT_EQ(far.points, far_points);
  // Sampled over its surface, the box's centroid is its centre in x and y
  // (the top face lifts z).
  EXPECT_NEAR(far.centroid.x(), 2.0, 0.01);
  EXPECT_NEAR(far.centroid.y(), -0.6, 0.01);
  EXPECT_TRUE(far.min.isApprox(Eigen::Vector3d(1.9, -0.75, 0.0), 0.005)) << far.min.transpose();
  EXPECT_TRUE(far.max.isApprox(Eigen::Vector3d(2.1, -0.45, 0.3), 0.005)) << far.max.transpose();
  EXPECT_NEAR(near.min.z(), 0.0, 1e-9);  // extended to the floor the removal cut away
  EXPECT_NEAR(near.max.z(), 0.2, 0.002);
  EXPECT_NEAR(near.max.x() - near.min.x(), 0.1, 0.002);
  EXPECT_FALSE(near.cylinder_fit);
}

TEST(ObjectDetector, TheFloorIsNoObjectAndPointsJustAboveItStay) {
  Noise noise(2);
  Cloud floor_only;
  add_floor(&floor_only, 0.5, 3.0, -1.5, 1.5, 0.0, 0.02, 0.015, &noise);
  EXPECT_TRUE(detect_objects(floor_only, no_completion()).empty());
  // A flat 4 cm mat on the floor: its top survives the 2 cm tolerance.
  Cloud mat = floor_only;
  for (double x = 1.0; x <= 1.3; x += 0.01)
    for (double y = 0.0; y <= 0.3; y += 0.01) add(&mat, x, y, 0.04);
  const auto objects = detect_objects(mat, no_completion());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_NEAR(objects[0].max.z(), 0.04, 1e-6);
  EXPECT_NEAR(objects[0].min.z(), 0.0, 1e-9);
}

TEST(ObjectDetector, RansacFindsTheFloorWhenItsHeightIsNotKnown) {
  Noise noise(3);
  Cloud cloud;
  add_floor(&cloud, 0.5, 3.0, -1.5, 1.5, 0.05, 0.02, 0.004, &noise);  // the floor 5 cm above base_link
  add_box(&cloud, {1.5, 0.0, 0.05 + 0.15}, {0.2, 0.2, 0.3}, 2000, &noise);
  DetectorConfig c = no_completion();
  c.use_known_floor = false;
  const auto objects = detect_objects(cloud, c);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_NEAR(objects[0].min.z(), 0.05, 0.005);  // down to the plane SAC found
  EXPECT_NEAR(objects[0].max.z(), 0.35, 0.002);
  // The known floor at 0 would keep the raised floor as one huge object, too large to be one.
  EXPECT_EQ(detect_objects(cloud, no_completion()).size(), 0u);
}

TEST(ObjectDetector, ClustersOutsideTheSizeOrPointRangeAreNotObjects) {
  Noise noise(4);
  Cloud cloud;
  add_box(&cloud, {1.5, 0.0, 0.1}, {0.1, 0.1, 0.2}, 800, &noise);   // fits
  add_box(&cloud, {1.5, 0.8, 0.02}, {0.01, 0.01, 0.04}, 100, &noise);  // 1 cm across: too small
  add_box(&cloud, {2.5, -0.8, 0.5}, {0.05, 1.6, 1.0}, 20000, &noise);  // a 1.6 m wall: too large
  for (int i = 0; i < 10; ++i) add(&cloud, 1.0, -0.8 + 0.005 * i, 0.3);  // 10 points: noise
  const auto objects = detect_objects(cloud, no_completion());
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_NEAR(objects[0].centroid.y(), 0.0, 0.01);
  DetectorConfig loose = no_completion();
  loose.min_cluster_points = 5;
  loose.min_size_m = Eigen::Vector3d::Zero();
  loose.max_size_m = Eigen::Vector3d(2.0, 2.0, 2.0);
  EXPECT_EQ(detect_objects(cloud, loose).size(), 4u);
  loose.max_cluster_points = 5000;  // the wall has about 20000
  EXPECT_EQ(detect_objects(cloud, loose).size(), 3u);
}

TEST(ObjectDetector, ClusteringOnVoxelsOrOnPointsFindsTheSameObjects) {
  Noise noise(5);
  Cloud cloud;
  add_box(&cloud, {1.5, 0.0, 0.1}, {0.1, 0.1, 0.2}, 800, &noise);
  add_box(&cloud, {1.5, 0.3, 0.1}, {0.1, 0.1, 0.2}, 800, &noise);  // 20 cm apart
  DetectorConfig on_points = no_completion();
  on_points.voxel_leaf_m = 0.0;
  const auto a = detect_objects(cloud, no_completion()), b = detect_objects(cloud, on_points);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a[i].points, b[i].points);
    EXPECT_TRUE(a[i].centroid.isApprox(b[i].centroid, 1e-6));
    EXPECT_TRUE(a[i].max.isApprox(b[i].max, 1e-6));
  }
}

TEST(ObjectDetector, ACircleThroughAHalfSeenCylinderRecoversItsAxis) {
  // A can of radius 5 cm seen by stereo from one side: dense points, 1 mm noise.
  Noise noise(6);
  Cloud cloud;
  const Eigen::Vector2d centre(1.5, 0.3);
  add_half_cylinder(&cloud, centre, 0.05, 0.2, 2000, 0.001, &noise);
  const auto raw = detect_objects(cloud, no_completion());
  ASSERT_EQ(raw.size(), 1u);
  // Uncompleted, the centroid sits about 2r/pi in front of the axis and the box is half as deep.
  EXPECT_GT((raw[0].centroid.head<2>() - centre).norm(), 0.02);
  const auto objects = detect_objects(cloud, DetectorConfig{});
  ASSERT_EQ(objects.size(), 1u);
  const DetectedObject& o = objects[0];
  EXPECT_TRUE(o.cylinder_fit);
  EXPECT_FALSE(o.radius_from_silhouette);
  EXPECT_LT((o.centroid.head<2>() - centre).norm(), 0.005);
  EXPECT_NEAR(o.radius_m, 0.05, 0.005);
  EXPECT_NEAR(o.max.x() - o.min.x(), 0.1, 0.01);
  EXPECT_NEAR(o.max.y() - o.min.y(), 0.1, 0.01);
  EXPECT_NEAR(o.centroid.z(), 0.1, 0.002);  // the box's middle, the box down to the floor
  EXPECT_NEAR(o.min.z(), 0.0, 1e-9);
}

TEST(ObjectDetector, AFewLaserColumnsOnACanGiveItsAxisFromTheSilhouette) {
  // A 3.3 cm can 1.3 m ahead as the LMS sees it: beams 1 degree apart (2.2 cm
  // there), so three columns of points, each at several heights, 5 mm noise
  // along the beam.
  Noise noise(7);
  Cloud cloud;
  const double r = 0.033, cx = 1.3;
  for (int beam = -1; beam <= 1; ++beam) {
    const double y = 1.267 * std::tan(beam * std::numbers::pi / 180.0);
    for (double z = 0.03; z <= 0.11; z += 0.02) {
      for (int repeat = 0; repeat < 2; ++repeat) add(&cloud, cx - std::sqrt(r * r - y * y) + noise.gaussian(0.005), y, z);
    }
  }
  const auto objects = detect_objects(cloud, DetectorConfig{});
  ASSERT_EQ(objects.size(), 1u);
  const DetectedObject& o = objects[0];
  EXPECT_TRUE(o.cylinder_fit);
  EXPECT_TRUE(o.radius_from_silhouette);
  EXPECT_NEAR(o.centroid.x(), cx, 0.01);
  EXPECT_NEAR(o.centroid.y(), 0.0, 0.005);
  EXPECT_NEAR(o.radius_m, r, 0.01);
}

TEST(ObjectDetector, AConcaveCornerIsNotACylinder) {
  // The inside of a corner facing the robot: a circle through it would bulge toward the robot.
  Cloud cloud;
  for (int i = 0; i <= 40; ++i) {
    const double a = -std::numbers::pi / 2 + std::numbers::pi * i / 40.0;
    for (double z = 0.03; z <= 0.2; z += 0.01) add(&cloud, 1.5 + 0.06 * std::cos(a), 0.06 * std::sin(a), z);
  }
  const auto objects = detect_objects(cloud, DetectorConfig{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_FALSE(objects[0].cylinder_fit);
}

config::YamlNode detector_yaml(const std::string& text) {
  return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("detector.yaml"), "detector");
}

TEST(ObjectDetector, ConfigLoadsKnownFieldsAndRejectsUnknownOnesAndBadRanges) {
  const DetectorConfig c = load_detector_config(
      detector_yaml("{use_known_floor: false, floor_tolerance: 0.03, cluster_tolerance: 0.04, min_cluster_points: 20, "
           "min_size: [0.01, 0.01, 0.02], max_size: [0.5, 0.5, 0.8], complete_upright_cylinders: false}"));
  EXPECT_FALSE(c.use_known_floor);
  EXPECT_DOUBLE_EQ(c.floor_tolerance_m, 0.03);
  EXPECT_DOUBLE_EQ(c.cluster_tolerance_m, 0.04);
  EXPECT_EQ(c.min_cluster_points, 20);
  EXPECT_TRUE(c.min_size_m.isApprox(Eigen::Vector3d(0.01, 0.01, 0.02)));
  EXPECT_TRUE(c.max_size_m.isApprox(Eigen::Vector3d(0.5, 0.5, 0.8)));
  EXPECT_FALSE(c.complete_upright_cylinders);
  EXPECT_EQ(c.max_cluster_points, DetectorConfig{}.max_cluster_points);
  EXPECT_THROW(load_detector_config(detector_yaml("{cluster_tolerence: 0.04}")), config::LoadError);
  EXPECT_THROW(load_detector_config(detector_yaml("{min_size: [0.1, 0.1]}")), config::LoadError);
  EXPECT_THROW(load_detector_config(detector_yaml("{min_size: [0.5, 0.5, 0.5], max_size: [0.4, 1, 1]}")), config::LoadError);
  EXPECT_THROW(load_detector_config(detector_yaml("{min_cluster_points: 0}")), config::LoadError);
}

}  // namespace
}  // namespace perception
