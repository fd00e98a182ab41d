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

// Points on a 1 cm lattice (many at exactly the same distance from a query
// on it: ties) and scattered ones, some duplicated.
PointCloud lattice_and_scatter(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  PointCloud c;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      Point p;
      p.x = 0.01f * static_cast<float>(i), p.y = 0.01f * static_cast<float>(j), p.z = 0.0f;
      c.push_back(p);
    }
  }
  for (int i = 0; i < 3000; ++i) {
    Point p;
    p.x = u(rng), p.y = u(rng), p.z = 0.2f * u(rng);
    c.push_back(p);
    if (i % 7 == 0) c.push_back(p);  // a duplicate: the lower index wins
  }
  return c;
}

TEST(RadiusGrid, NearestAndAnyWithinAreTheBruteForceAnswersBitForBit) {
  const PointCloud cloud = lattice_and_scatter(5);
  const float radius = 0.1f;
  const RadiusGrid grid(cloud, radius);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-0.4f, 0.4f);
  for (int q = 0; q < 4000; ++q) {
    // Every fourth query on a lattice point or on a cloud point.
    Point query;
    if (q % 4 == 0) query = cloud[static_cast<std::size_t>(q) % cloud.size()];
    else query.x = u(rng), query.y = u(rng), query.z = 0.25f * u(rng);
    std::int64_t want = -1;
    float want_d2 = std::numeric_limits<float>::infinity();
    bool want_any = false;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const float dx = cloud[i].x - query.x, dy = cloud[i].y - query.y, dz = cloud[i].z - query.z;
      const float d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > radius * radius) continue;
      want_any = want_any || d2 <= (0.5f * radius) * (0.5f * radius);
      if (d2 < want_d2) want = static_cast<std::int64_t>(i), want_d2 = d2;  // the first of equals: the lower index
    }
    float d2 = 0.0f;
    ASSERT_EQ(grid.nearest(query.x, query.y, query.z, &d2), want) << "query " << q;
    ASSERT_EQ(std::memcmp(&d2, &want_d2, sizeof d2), 0) << "query " << q;
    ASSERT_EQ(grid.any_within(query.x, query.y, query.z, 0.5f * radius), want_any) << "query " << q;
  }
}

}  // namespace
}  // namespace perception::detail
