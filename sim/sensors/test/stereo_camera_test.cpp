// The stereo pair against analytic scenes (second paper, section 3).
#include "sim/stereo_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/sensor_scenes.h"
#include "sim/ray_caster.h"
#include "sim/world.h"

namespace sim {
namespace {

StereoConfig quiet() {
  StereoConfig c;
  c.disparity_sigma_px = 0.0;
  c.speckle_rate = 0.0;
  c.subpixel_steps = 256;
  return c;
}

drivers::StereoFrame capture(const WorldModel& w, const StereoConfig& c, std::uint64_t seed = 1, int threads = 1) {
  const RobotModel robot = test::pioneer();
  const World world(w, &robot, {});
  RayCaster caster(world, {world.robot_body_name()});
  StereoCamera camera(c, world, RandomStream(seed));
  return camera.capture(world, caster, threads);
}

std::size_t valid(const drivers::StereoFrame& f) {
  std::size_t n = 0;
  for (float d : f.disparity_px) n += std::isfinite(d);
  return n;
}

TEST(Stereo, BaselineAndIntrinsicsComeFromTheRobotAndTheConfig) {
  WorldModel w = test::empty_room();
  const auto f = capture(w, quiet());
  EXPECT_NEAR(f.baseline_m, 0.12, 1e-9);
  EXPECT_EQ(f.width, 320u);
  EXPECT_NEAR(f.fx, 160.0 / std::tan(10.0 * M_PI / 180.0), 1e-9);  // 20 degree field of view
  EXPECT_EQ(f.cloud.points.size(), 320u * 240u);
}

TEST(Stereo, NoiseFreeDepthOfAWallIsExact) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {2.55, 0, 1}, {0.1, 6, 2}, "grey");
  const auto f = capture(w, quiet());
  // The left camera sits at x = 0.03 - 0.06 + 0.02 = -0.01 in the base frame.
  const double z = 2.5 - (-0.01);
  const std::size_t centre = 120 * 320 + 160;
  ASSERT_TRUE(std::isfinite(f.cloud.points[centre].z));
  EXPECT_NEAR(f.cloud.points[centre].z, z, 0.002);
  EXPECT_NEAR(f.disparity_px[centre], f.fx * 0.12 / z, 1.0 / 256);
}

TEST(Stereo, NoDepthOnTheOccludedSideOfADepthEdge) {
  // A post in front of a wall: the band of wall just left of the post in the
  // left image is hidden from the right camera.
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {3.05, 0, 1}, {0.1, 6, 2}, "grey");
  test::add_box(&w, "post", {1.5, 0, 0.5}, {0.1, 0.1, 1.0}, "grey");
  const auto f = capture(w, quiet());
  const int row = 120;
  // Find the post's columns: the nearest depths in the row.
  int first = -1, last = -1;
  for (int u = 0; u < 320; ++u) {
    const float z = f.cloud.points[static_cast<std::size_t>(row * 320 + u)].z;
    if (std::isfinite(z) && z < 2.0f) {
      if (first < 0) first = u;
      last = u;
    }
  }
  ASSERT_GT(first, 10);
  ASSERT_LT(last, 310);
  // Disparity difference between wall and post = width of the occluded band.
  const double band = f.fx * 0.12 * (1.0 / (1.5 - 0.05 + 0.01) - 1.0 / (3.0 + 0.01));
  ASSERT_GT(band, 4.0);
  int left_nan = 0, right_nan = 0;
  const int width = static_cast<int>(band) - 1;
  for (int k = 1; k <= width; ++k) {
    left_nan += std::isnan(f.disparity_px[static_cast<std::size_t>(row * 320 + first - k)]);
    right_nan += std::isnan(f.disparity_px[static_cast<std::size_t>(row * 320 + last + k)]);
  }
  EXPECT_EQ(left_nan, width);   // occluded from the right camera
  EXPECT_EQ(right_nan, 0);      // seen by both
}

TEST(Stereo, DepthErrorGrowsWithTheSquareOfDistance) {
  StereoConfig c = quiet();
  c.disparity_sigma_px = 0.5;
  c.subpixel_steps = 16;
  std::vector<double> ratio;
  for (const double distance : {1.0, 2.0, 4.0}) {
    WorldModel w = test::empty_room();
    test::add_box(&w, "wall", {distance + 0.05, 0, 1.5}, {0.1, 20, 3}, "grey");
    const auto f = capture(w, c, 7);
    const double z_true = distance + 0.01;
    double sum2 = 0;
    int n = 0;
    for (std::size_t v = 60; v < 100; ++v) {  // rows above the horizon see only the wall
      for (std::size_t u = 0; u < 320; ++u) {
        const auto& p = f.cloud.points[v * 320 + u];
        if (!std::isfinite(p.z)) continue;
        sum2 += (p.z - z_true) * (p.z - z_true);
        ++n;
      }
    }
    ASSERT_GT(n, 5000);
    const double sigma_z = std::sqrt(sum2 / n);
    const double predicted = z_true * z_true * 0.5 / (f.fx * f.baseline_m);
    ratio.push_back(sigma_z / predicted);
  }
  for (double r : ratio) EXPECT_NEAR(r, 1.0, 0.15);
}

TEST(Stereo, NoDepthOnTexturelessWalls) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "white_wall", {2.05, 0, 1.5}, {0.1, 20, 3}, "plain_white");
  test::add_box(&w, "grey_post", {1.5, 0, 0.25}, {0.1, 0.1, 0.5}, "grey");
  StereoConfig c;  // with the default noise
  c.speckle_rate = 0.0;
  const auto f = capture(w, c);
  std::size_t upper = 0;
  for (std::size_t i = 0; i < 100 * 320; ++i) upper += std::isfinite(f.disparity_px[i]);
  EXPECT_EQ(upper, 0u);     // the upper rows see only the white wall
  EXPECT_GT(valid(f), 100u);  // the textured post in front still matches
}

TEST(Stereo, SpecklesAppearAtTheConfiguredRate) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {2.05, 0, 1.5}, {0.1, 20, 3}, "grey");
  StereoConfig c = quiet();
  c.speckle_rate = 0.02;
  const auto f = capture(w, c);
  const auto clean = capture(w, quiet());
  int speckles = 0, total = 0;
  for (std::size_t i = 0; i < f.disparity_px.size(); ++i) {
    if (!std::isfinite(clean.disparity_px[i])) continue;
    ++total;
    speckles += !(std::fabs(f.disparity_px[i] - clean.disparity_px[i]) < 0.01f);
  }
  const double rate = static_cast<double>(speckles) / total;
  EXPECT_NEAR(rate, 0.02, 4 * std::sqrt(0.02 * 0.98 / total) + 0.002);
}

TEST(Stereo, SameFrameForOneAndTwoThreads) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {3.05, 0, 1}, {0.1, 6, 2}, "grey");
  test::add_cylinder(&w, "can", {1.5, 0.05, 0.06}, 0.033, 0.12, "grey");
  const auto a = capture(w, StereoConfig{}, 9, 1);
  const auto b = capture(w, StereoConfig{}, 9, 2);
  ASSERT_EQ(a.disparity_px.size(), b.disparity_px.size());
  EXPECT_EQ(std::memcmp(a.disparity_px.data(), b.disparity_px.data(), a.disparity_px.size() * sizeof(float)), 0);
  for (std::size_t i = 0; i < a.cloud.points.size(); ++i) {
    const auto &p = a.cloud.points[i], &q = b.cloud.points[i];
    ASSERT_EQ(std::memcmp(&p.x, &q.x, 3 * sizeof(float)), 0) << i;  // NaN-safe, bit for bit
    ASSERT_EQ(p.r, q.r);
  }
  EXPECT_GT(valid(a), 1000u);
}

}  // namespace
}  // namespace sim
