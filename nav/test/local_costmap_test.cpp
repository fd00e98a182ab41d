#include "nav/local_costmap.h"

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
using drivers::seconds_to_ns;


// Points filling a box at `step` spacing, in base_link.
std::vector<Eigen::Vector3f> box(double x0, double x1, double y0, double y1, double z0, double z1, double step = 0.02) {
  std::vector<Eigen::Vector3f> out;
  for (double x = x0; x <= x1 + 1e-9; x += step) {
    for (double y = y0; y <= y1 + 1e-9; y += step) {
      for (double z = z0; z <= z1 + 1e-9; z += step) {
        out.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      }
    }
  }
  return out;
}

std::vector<Eigen::Vector3f> point(double x, double y, double z) {
  return {Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z))};
}

config::YamlNode yaml(const std::string& text) {
  return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("test.yaml"), "");
}

TEST(LocalCostmap, DefaultsFollowTable1AndTheRobot) {
  const LocalCostmap map;
  EXPECT_EQ(map.size_x(), 120);
  EXPECT_EQ(map.size_y(), 120);
  EXPECT_DOUBLE_EQ(map.resolution_m(), 0.05);
  EXPECT_DOUBLE_EQ(map.origin_x_m(), -3.0);
  EXPECT_DOUBLE_EQ(map.origin_y_m(), -3.0);
  ASSERT_EQ(map.layer_count(), 2u);
  EXPECT_NEAR(map.inscribed_radius_m(0), 0.19, 1e-12);
  EXPECT_NEAR(map.inscribed_radius_m(1), 0.09, 1e-12);
  EXPECT_NEAR(map.circumscribed_radius_m(0), std::hypot(0.23, 0.19), 1e-12);
  EXPECT_NEAR(map.circumscribed_radius_m(1), std::hypot(0.20, 0.10), 1e-12);
  EXPECT_EQ(map.config().observation_persistence_s, 5.0);
  EXPECT_EQ(map.config().inflation_radius_m, 0.24);
}

TEST(LocalCostmap, MarksOnlyPointsInALayersHeightBand) {
  LocalCostmap map;
  std::vector<Eigen::Vector3f> cloud;
  for (const auto& p : {point(1.025, 0.025, 0.01),    // floor: below every band
                        point(1.025, 0.525, 0.10),    // base band
                        point(1.025, -0.525, 0.40),   // upper band
                        point(1.025, 1.025, 0.80)}) {  // above the robot
    cloud.push_back(p[0]);
  }
  map.update(cloud, kSensor, {}, 0);
  EXPECT_EQ(map.cost_at(1.025, 0.025), kCostFree);
  EXPECT_EQ(map.layer_cost_at(0, 1.025, 0.525), kCostLethal);
  EXPECT_EQ(map.layer_cost_at(1, 1.025, 0.525), kCostFree);
  EXPECT_EQ(map.layer_cost_at(0, 1.025, -0.525), kCostFree);
  EXPECT_EQ(map.layer_cost_at(1, 1.025, -0.525), kCostLethal);
  EXPECT_EQ(map.cost_at(1.025, 1.025), kCostFree);
  EXPECT_EQ(map.cost_at(1.025, 0.525), kCostLethal);  // combined = max over layers
  EXPECT_EQ(map.cost_at(1.025, -0.525), kCostLethal);
  // Band edges: [min, max).
  LocalCostmap edges;
  std::vector<Eigen::Vector3f> e = {Eigen::Vector3f(1.025f, 0.025f, 0.2599f), Eigen::Vector3f(1.525f, 0.025f, 0.2601f)};
  edges.update(e, kSensor, {}, 0);
  EXPECT_EQ(edges.layer_cost_at(0, 1.025, 0.025), kCostLethal);
  EXPECT_EQ(edges.layer_cost_at(1, 1.025, 0.025), kCostFree);
  EXPECT_EQ(edges.layer_cost_at(0, 1.525, 0.025), kCostFree);
  EXPECT_EQ(edges.layer_cost_at(1, 1.525, 0.025), kCostLethal);
}

TEST(LocalCostmap, IgnoresPointsBeyondObstacleRange) {
  LocalCostmapConfig config;
  config.width_m = 12.0;
  config.height_m = 12.0;
  LocalCostmap map(config);
  std::vector<Eigen::Vector3f> cloud = point(4.825, 0.025, 0.1);
  cloud.push_back(point(5.225, 0.025, 0.1)[0]);  // 5.125 m from the sensor
  map.update(cloud, kSensor, {}, 0);
  EXPECT_EQ(map.cost_at(4.825, 0.025), kCostLethal);
  EXPECT_EQ(map.cost_at(5.225, 0.025), kCostFree);
}

TEST(LocalCostmap, ClearsByRaytracingInTheSameLayer) {
  LocalCostmap map;
  map.update(point(1.025, 0.025, 0.1), kSensor, {}, 0);
  map.update(point(1.025, 1.025, 0.4), kSensor, {}, seconds_to_ns(0.1));
  ASSERT_EQ(map.layer_cost_at(0, 1.025, 0.025), kCostLethal);
  // An upper-band ray through the base obstacle leaves it alone...
  map.update(point(2.025, 0.025, 0.4), kSensor, {}, seconds_to_ns(0.2));
  EXPECT_EQ(map.layer_cost_at(0, 1.025, 0.025), kCostLethal);
  // ... a base-band ray to a point behind it clears it and marks its end.
  map.update(point(2.025, 0.025, 0.1), kSensor, {}, seconds_to_ns(0.4));
  EXPECT_EQ(map.layer_cost_at(0, 1.025, 0.025), kCostFree);
  EXPECT_EQ(map.layer_cost_at(0, 2.025, 0.025), kCostLethal);
  EXPECT_EQ(map.layer_cost_at(1, 1.025, 1.025), kCostLethal);  // not on that ray
  // A ray cut at raytrace_range still clears up to there.
  LocalCostmapConfig short_rays;
  short_rays.raytrace_range_m = 1.0;
  LocalCostmap cut(short_rays);
  cut.update(point(0.825, 0.025, 0.1), kSensor, {}, 0);
  cut.update(point(1.525, 0.025, 0.1), kSensor, {}, 1);
  cut.update(point(2.525, 0.025, 0.1), kSensor, {}, 2);
  EXPECT_EQ(cut.cost_at(0.825, 0.025), kCostFree);      // 0.725 m from the sensor: cleared
  EXPECT_EQ(cut.cost_at(1.525, 0.025), kCostLethal);    // 1.425 m: beyond the cut ray
  EXPECT_EQ(cut.cost_at(2.525, 0.025), kCostLethal);
}

TEST(LocalCostmap, SameCloudRaysDoNotEraseItsOwnObstacles) {
  LocalCostmap map;
  std::vector<Eigen::Vector3f> cloud = point(1.025, 0.025, 0.1);
  cloud.push_back(point(2.025, 0.025, 0.1)[0]);  // behind it, on the same ray
  map.update(cloud, kSensor, {}, 0);
  EXPECT_EQ(map.cost_at(1.025, 0.025), kCostLethal);
  EXPECT_EQ(map.cost_at(2.025, 0.025), kCostLethal);
}

TEST(LocalCostmap, ForgetsAfterThePersistence) {
  LocalCostmap map;
  map.update(point(1.025, 0.025, 0.1), kSensor, {}, 0);
  map.update({}, kSensor, {}, seconds_to_ns(4.9));
  EXPECT_EQ(map.cost_at(1.025, 0.025), kCostLethal);
  map.update({}, kSensor, {}, seconds_to_ns(5.0));
  EXPECT_EQ(map.cost_at(1.025, 0.025), kCostLethal);  // exactly 5 s old: kept
  map.update({}, kSensor, {}, seconds_to_ns(5.05));
  EXPECT_EQ(map.cost_at(1.025, 0.025), kCostFree);
  EXPECT_EQ(map.cost_at(1.075, 0.025), kCostFree);  // inflation gone too
  // Seeing it again restarts the clock.
  map.update(point(1.025, 0.025, 0.1), kSensor, {}, seconds_to_ns(6.0));
  map.update(point(1.025, 0.025, 0.1), kSensor, {}, seconds_to_ns(10.0));
  map.update({}, kSensor, {}, seconds_to_ns(14.0));
  EXPECT_EQ(map.cost_at(1.025, 0.025), kCostLethal);
  EXPECT_EQ(map.last_seen_ns(0, 80, 60), seconds_to_ns(10.0));
}

TEST(LocalCostmap, UpdateDueFollowsTheUpdatePeriod) {
  LocalCostmap map;
  EXPECT_TRUE(map.update_due(0));
  map.update({}, kSensor, {}, seconds_to_ns(1.0));
  EXPECT_FALSE(map.update_due(seconds_to_ns(1.1)));
  EXPECT_TRUE(map.update_due(seconds_to_ns(1.2)));
}

TEST(LocalCostmap, PointsAreTransformedByTheOdometryPose) {
  LocalCostmap map;
  const Pose2D pose{1.0, 1.0, std::numbers::pi / 2};
  map.update(point(1.0, 0.0, 0.1), kSensor, pose, 0);  // 1 m ahead of a robot facing +y
  EXPECT_EQ(map.cost_at(1.01, 2.01), kCostLethal);
  EXPECT_EQ(map.cost_at(2.01, 1.01), kCostFree);
}

TEST(LocalCostmap, RecentresKeepingObstaclesAtTheirOdomPositions) {
  LocalCostmap map;
  map.update(point(1.025, 0.525, 0.1), kSensor, {}, 0);
  int ix0 = 0, iy0 = 0;
  ASSERT_TRUE(map.world_to_cell(1.025, 0.525, &ix0, &iy0));
  // Move; the new cloud sees nothing near the obstacle.
  map.update({}, kSensor, {1.5, 1.0, 0.7}, seconds_to_ns(0.2));
  EXPECT_DOUBLE_EQ(map.origin_x_m(), 1.5 - 3.0);
  EXPECT_DOUBLE_EQ(map.origin_y_m(), 1.0 - 3.0);
  int ix1 = 0, iy1 = 0;
  ASSERT_TRUE(map.world_to_cell(1.025, 0.525, &ix1, &iy1));
  EXPECT_EQ(ix1, ix0 - 30);
  EXPECT_EQ(iy1, iy0 - 20);
  EXPECT_EQ(map.cost_at(1.025, 0.525), kCostLethal);
  EXPECT_EQ(map.cost(0, ix1, iy1), kCostLethal);
  EXPECT_EQ(map.cost_at(1.075, 0.525), kCostInscribed);  // inflation re-computed around it
  // Far away the obstacle leaves the window and is not a ghost on return.
  map.update({}, kSensor, {10.0, 0.0, 0.0}, seconds_to_ns(0.4));
  EXPECT_EQ(map.cost_at(1.025, 0.525), kCostNoInformation);
  map.update({}, kSensor, {0.0, 0.0, 0.0}, seconds_to_ns(0.6));
  EXPECT_EQ(map.cost_at(1.025, 0.525), kCostFree);
  // recenter() alone also keeps the data.
  LocalCostmap other;
  other.update(point(1.025, 0.525, 0.1), kSensor, {}, 0);
  other.recenter({-1.0, -0.5, 0.0});
  EXPECT_EQ(other.cost_at(1.025, 0.525), kCostLethal);
}

TEST(LocalCostmap, InflationCostsDecayBeyondTheInscribedRadius) {
  LocalCostmap map;
  std::vector<Eigen::Vector3f> cloud = point(1.025, 0.025, 0.1);  // base band
  cloud.push_back(point(-0.975, 0.025, 0.4)[0]);                 // upper band
  map.update(cloud, kSensor, {}, 0);
  const double k = map.config().cost_scaling_factor;
  auto expected = [&](double d, double inscribed) -> int {
    if (d == 0.0) return kCostLethal;
    if (d <= inscribed) return kCostInscribed;
    if (d <= 0.24) return static_cast<int>(252.0 * std::exp(-k * (d - inscribed)));
    return kCostFree;
  };
  int previous = 255;
  for (int i = 0; i <= 6; ++i) {
    const double d = 0.05 * i;
    const int base = map.layer_cost_at(0, 1.025 + d, 0.025);
    const int upper = map.layer_cost_at(1, -0.975 - d, 0.025);
    EXPECT_EQ(base, expected(d, 0.19)) << "base at " << d;
    EXPECT_EQ(upper, expected(d, 0.09)) << "upper at " << d;
    EXPECT_LE(base, previous);
    previous = base;
  }
  EXPECT_EQ(map.layer_cost_at(0, 1.225, 0.025), 228);  // 0.20 m: 252 e^-0.1
  EXPECT_EQ(map.layer_cost_at(1, -1.125, 0.025), 138); // 0.15 m: 252 e^-0.6
  // Diagonal distances use the Euclidean transform: (3, 3) cells = 0.212 m.
  EXPECT_EQ(map.layer_cost_at(0, 1.175, 0.175), expected(0.15 * std::sqrt(2.0), 0.19));
}

TEST(LocalCostmap, FootprintClearingRemovesHitsOnTheRobot) {
  LocalCostmap map;
  map.update(point(0.125, 0.025, 0.1), kSensor, {}, 0);
  EXPECT_EQ(map.cost_at(0.125, 0.025), kCostFree);
  LocalCostmapConfig off;
  off.footprint_clearing = false;
  LocalCostmap keep(off);
  keep.update(point(0.125, 0.025, 0.1), kSensor, {}, 0);
  EXPECT_EQ(keep.cost_at(0.125, 0.025), kCostLethal);
}

// Second paper, section 4: the base may pass under a shelf that only the
// upper footprint can hit.
TEST(LocalCostmap, AnOverhangBlocksOnlyTheUpperFootprint) {
  LocalCostmap shelf;  // underside at 0.5 m, from x = 1.0 on
  shelf.update(box(1.01, 1.99, -0.49, 0.49, 0.5, 0.5), {0.0f, 0.0f, 0.4f}, {}, 0);
  LocalCostmap crate;  // the same area at 0.1 m
  crate.update(box(1.01, 1.99, -0.49, 0.49, 0.1, 0.1), {0.0f, 0.0f, 0.4f}, {}, 0);
  LocalCostmap high;   // a shelf above the robot
  high.update(box(1.01, 1.99, -0.49, 0.49, 0.7, 0.7), {0.0f, 0.0f, 0.4f}, {}, 0);

  // The base front (x + 0.23) is under the shelf, the upper front (x + 0.20) not yet.
  const Pose2D under{0.785, 0.0, 0.0};
  EXPECT_FALSE(shelf.layer_footprint_in_collision(0, under));
  EXPECT_FALSE(shelf.layer_footprint_in_collision(1, under));
  EXPECT_FALSE(shelf.footprint_in_collision(under));
  EXPECT_TRUE(crate.footprint_in_collision(under));
  EXPECT_TRUE(crate.layer_footprint_in_collision(0, under));
  // One more step and the mast hits the shelf.
  const Pose2D hit{0.85, 0.0, 0.0};
  EXPECT_TRUE(shelf.footprint_in_collision(hit));
  EXPECT_TRUE(shelf.layer_footprint_in_collision(1, hit));
  EXPECT_FALSE(shelf.layer_footprint_in_collision(0, hit));
  // Turned sideways the upper part is only 0.10 m deep.
  EXPECT_FALSE(shelf.footprint_in_collision({0.85, 0.0, std::numbers::pi / 2}));
  // Backing in: the upper footprint reaches 0.09 m behind.
  EXPECT_FALSE(shelf.footprint_in_collision({0.905, 0.0, std::numbers::pi}));
  EXPECT_TRUE(shelf.footprint_in_collision({0.93, 0.0, std::numbers::pi}));
  // Nothing at 0.7 m touches the robot.
  EXPECT_FALSE(high.footprint_in_collision({1.5, 0.0, 0.0}));
  EXPECT_EQ(high.cost_at(1.5, 0.0), kCostFree);
}

TEST(LocalCostmap, PaddingGrowsTheFootprint) {
  LocalCostmap map;
  map.update(point(0.525, 0.025, 0.1), kSensor, {}, 0);  // cell [0.50, 0.55)
  EXPECT_NEAR(map.obstacle_distance_m(0, 65, 60), 0.25, 1e-9);  // from the cell at x = 0.275
  EXPECT_GT(map.obstacle_distance_m(1, 65, 60), 1e5);             // nothing in the upper band
  // The base front at 0.23 + x: 3 cm short of the cell at x = 0.24.
  const Pose2D pose{0.24, 0.0, 0.0};
  EXPECT_FALSE(map.footprint_in_collision(pose));
  EXPECT_FALSE(map.footprint_in_collision(pose, 0.02));
  EXPECT_TRUE(map.footprint_in_collision(pose, 0.04));
  EXPECT_TRUE(map.layer_footprint_in_collision(0, pose, 0.04));
  EXPECT_FALSE(map.layer_footprint_in_collision(1, pose, 0.04));
  // Corners are mitred: the padded corner reaches the cell diagonally.
  LocalCostmap corner;
  corner.update(point(0.275, 0.225, 0.1), kSensor, {}, 0);  // cell [0.25, 0.30) x [0.20, 0.25)
  EXPECT_FALSE(corner.footprint_in_collision({0.0, 0.0, 0.0}, 0.015));
  EXPECT_TRUE(corner.footprint_in_collision({0.0, 0.0, 0.0}, 0.025));
}

// The distance-transform shortcuts agree with a brute-force overlap test:
// dense samples of the footprint (no false negatives) and of the footprint
// grown by 5 mm (no false positives).
TEST(LocalCostmap, FootprintCheckMatchesBruteForce) {
  LocalCostmap map;
  std::vector<Eigen::Vector3f> cloud;
  for (int i = 0; i < 24; ++i) {  // posts on a circle, walls, a shelf
    const double a = 2.0 * std::numbers::pi * i / 24.0;
    for (const auto& p : box(1.2 * std::cos(a), 1.2 * std::cos(a) + 0.04, 1.2 * std::sin(a), 1.2 * std::sin(a) + 0.04,
                             0.1, 0.1)) {
      cloud.push_back(p);
    }
  }
  for (const auto& p : box(-2.0, 2.0, 2.0, 2.04, 0.2, 0.2)) cloud.push_back(p);
  for (const auto& p : box(-2.0, -1.6, -1.0, 1.0, 0.45, 0.45)) cloud.push_back(p);
  map.update(cloud, {0.0f, 0.0f, 0.3f}, {}, 0);

  auto sampled_hit = [&](const Pose2D& pose, double grow) {
    for (std::size_t l = 0; l < map.layer_count(); ++l) {
      const auto& fp = map.layer(l).footprint;  // axis-aligned rectangles here
      const double x0 = fp[0].x() - grow, x1 = fp[2].x() + grow, y0 = fp[0].y() - grow, y1 = fp[2].y() + grow;
      const drivers::CachedPose2D base_in_odom(pose);
      for (double x = x0; x <= x1 + 1e-12; x += 0.0025) {
        for (double y = y0; y <= y1 + 1e-12; y += 0.0025) {
          const Eigen::Vector2d q = base_in_odom.apply({x, y});
          if (map.layer_cost_at(l, q.x(), q.y()) == kCostLethal) return true;
        }
      }
    }
    return false;
  };
  int collisions = 0;
  int poses = 0;
  for (double x = -2.2; x <= 2.2; x += 0.137) {
    for (double y = -2.2; y <= 2.3; y += 0.119) {
      const Pose2D pose{x, y, 0.37 * x + 0.61 * y};
      const bool hit = map.footprint_in_collision(pose);
      ++poses;
      collisions += hit ? 1 : 0;
      if (!hit) {
        EXPECT_FALSE(sampled_hit(pose, -1e-6)) << x << " " << y;
      } else {
        EXPECT_TRUE(sampled_hit(pose, 0.005)) << x << " " << y;
      }
    }
  }
  EXPECT_GT(collisions, 20);
  EXPECT_LT(collisions, poses - 20);
}

TEST(LocalCostmap, RejectsInconsistentConfigs) {
  LocalCostmapConfig c;
  c.layers.clear();
  EXPECT_THROW(LocalCostmap{c}, std::invalid_argument);
  c = {};
  c.layers[0].footprint = {{0.1, 0.1}, {0.2, 0.1}, {0.2, 0.2}};  // origin outside
  EXPECT_THROW(LocalCostmap{c}, std::invalid_argument);
  c = {};
  c.layers[1].max_height_m = c.layers[1].min_height_m;
  EXPECT_THROW(LocalCostmap{c}, std::invalid_argument);
  c = {};
  c.resolution_m = 0.0;
  EXPECT_THROW(LocalCostmap{c}, std::invalid_argument);
}

TEST(LocalCostmap, LoadsItsConfig) {
  const LocalCostmapConfig defaults = load_local_costmap_config(yaml("{}"));
  EXPECT_EQ(defaults.width_m, 6.0);
  EXPECT_EQ(defaults.layers.size(), 2u);
  const LocalCostmapConfig c = load_local_costmap_config(yaml(R"(
width: 4.0
resolution: 0.1
observation_persistence: 2.5
footprint_clearing: false
layers:
  - {min_height: 0.0, max_height: 0.5, footprint: [[-0.2, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.2, 0.2]]}
)"));
  EXPECT_EQ(c.width_m, 4.0);
  EXPECT_EQ(c.height_m, 6.0);
  EXPECT_EQ(c.resolution_m, 0.1);
  EXPECT_EQ(c.observation_persistence_s, 2.5);
  EXPECT_FALSE(c.footprint_clearing);
  ASSERT_EQ(c.layers.size(), 1u);
  EXPECT_EQ(c.layers[0].footprint.size(), 4u);
  EXPECT_EQ(c.layers[0].max_height_m, 0.5);
  EXPECT_EQ(LocalCostmap(c).size_x(), 40);
  EXPECT_THROW(load_local_costmap_config(yaml("{widht: 4.0}")), config::LoadError);
  EXPECT_THROW(load_local_costmap_config(yaml("{resolution: -1}")), config::LoadError);
  EXPECT_THROW(load_local_costmap_config(yaml("{layers: [{min_height: 0.3, max_height: 0.1, footprint: "
                                              "[[-1, -1], [1, -1], [0, 1]]}]}")),
               config::LoadError);
  EXPECT_THROW(load_local_costmap_config(yaml("{layers: [{min_height: 0, max_height: 1, footprint: "
                                              "[[1, 1], [2, 1], [2, 2]]}]}")),
               config::LoadError);
}

}  // namespace
}  // namespace nav
