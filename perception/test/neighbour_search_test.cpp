// The neighbour queries behind Algorithm 1 (src/neighbour_search.h): the
// fast paths must give the plain paths' numbers bit for bit, since every
// viewpoint run's outputs hang on them.
#include "neighbour_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace perception::detail {
namespace {

// A noisy, slanted surface with holes, as a stereo frame is.
PointCloud organized_surface(std::uint32_t width, std::uint32_t height, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  std::uniform_real_distribution<float> hole(0.0f, 1.0f);
  PointCloud c;
  c.width = width;
  c.height = height;
  c.resize(static_cast<std::size_t>(width) * height);
  for (std::uint32_t v = 0; v < height; ++v) {
    for (std::uint32_t u = 0; u < width; ++u) {
      Point& p = c[v * width + u];
      const float z = 2.0f + 0.01f * static_cast<float>(u) + noise(rng) + (hole(rng) < 0.01f ? 1.5f : 0.0f);  // and speckles
      p.x = (static_cast<float>(u) - 20.0f) * z / 500.0f;
      p.y = (static_cast<float>(v) - 15.0f) * z / 500.0f;
      p.z = z;
      if (hole(rng) < 0.05f) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return c;
}

TEST(OrganizedSor, FourWindowsAtOnceGiveTheOneAtATimeDistancesBitForBit) {
  const PointCloud cloud = organized_surface(40, 30, 7);
  for (const int k : {20, 22, 24}) {
    WindowKnn four(cloud), one(cloud);
    int compared = 0;
    for (std::size_t i = 0; i + 3 < cloud.size(); ++i) {
      if (!four.four_full_windows(i, k)) continue;
      double out[4];
      four.mean_distance4(i, k, out);
      for (std::size_t lane = 0; lane < 4; ++lane) {
        const double expected = one.mean_distance(i + lane, k);
        EXPECT_EQ(std::memcmp(&out[lane], &expected, sizeof(double)), 0) << "pixel " << i + lane << ", k " << k;
        ++compared;
      }
    }
    EXPECT_GT(compared, 400) << "k " << k;  // the fast path was taken
  }
  // Not for k outside the one window's reach.
  WindowKnn knn(cloud);
  EXPECT_FALSE(knn.four_full_windows(20 * 15 + 10, 19));
  EXPECT_FALSE(knn.four_full_windows(20 * 15 + 10, 25));
}

TEST(OrganizedSor, KeepsWhatTheOneAtATimeStatisticsKeep) {
  const PointCloud cloud = organized_surface(64, 48, 11);
  pcl::Indices all;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (std::isfinite(cloud[i].z)) all.push_back(static_cast<pcl::index_t>(i));
  }
  const pcl::Indices kept = organized_statistical_outlier_removal(cloud, all, 20, 1.0);
  // The same statistics, one pixel at a time.
  WindowKnn one(cloud);
  std::vector<double> d;
  double sum = 0.0, sq_sum = 0.0;
  for (const auto i : all) {
    d.push_back(one.mean_distance(static_cast<std::size_t>(i), 20));
    sum += d.back();
    sq_sum += d.back() * d.back();
  }
  const auto n = static_cast<double>(all.size());
  const double threshold = sum / n + std::sqrt((sq_sum - sum * sum / n) / (n - 1));
  pcl::Indices expected;
  for (std::size_t j = 0; j < all.size(); ++j) {
    if (d[j] <= threshold) expected.push_back(all[j]);
  }
  EXPECT_EQ(kept, expected);
  EXPECT_LT(kept.size(), all.size());  // the speckles went
}

}  // namespace
}  // namespace perception::detail
