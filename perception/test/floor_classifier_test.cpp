#include "perception/floor_classifier.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perception {
namespace {

// A fan of points at 1 deg around +x at horizontal distance r, height z(i).
template <class Height>
std::vector<ScanPoint> fan(double r, Height z) {
  std::vector<ScanPoint> out;
  for (int i = -30; i <= 30; ++i) {
    const double a = i * M_PI / 180.0;
    ScanPoint p;
    p.p = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z(i));
    p.range_m = r;
    out.push_back(p);
  }
  return out;
}

int count(const std::vector<PointClass>& c, PointClass k) { return static_cast<int>(std::count(c.begin(), c.end(), k)); }

TEST(FloorClassifier, FlatNoisyFloorIsFloor) {
  // 5 mm of height noise: more than a slope test on 3 cm neighbours could take.
  const auto scan = fan(2.0, [](int i) { return 0.005 * std::sin(i * 1.7); });
  const auto previous = fan(1.9, [](int i) { return 0.004 * std::cos(i * 2.3); });
  const auto classes = classify_floor(scan, previous, FloorConfig{});
  EXPECT_EQ(count(classes, PointClass::kFloor), static_cast<int>(scan.size()));
}

TEST(FloorClassifier, TheFootOfASmallObjectIsNotFloor) {
  // The previous scan ran along the floor; this one climbs a 6.6 cm can's face
  // in the middle beams: their points sit 0-2 cm up, within epsilon_z, but on
  // a vertical surface.
  const auto previous = fan(1.5, [](int) { return 0.0; });
  auto scan = fan(1.5, [](int i) { return std::abs(i) <= 2 ? 0.015 : 0.0; });
  for (int k = 28; k <= 32; ++k) scan[static_cast<std::size_t>(k)].p.z() = 0.015 + 0.01 * (k - 28);
  for (int k = 28; k <= 32; ++k) scan[static_cast<std::size_t>(k)].p.x() -= 0.05;  // the can's face is nearer
  auto with_top = previous;
  with_top[30].p.z() = 0.066;  // and its top was seen before
  const auto classes = classify_floor(scan, with_top, FloorConfig{});
  EXPECT_EQ(classes[30], PointClass::kObstacle);
  EXPECT_EQ(classes[0], PointClass::kFloor);
  // Height alone decides above epsilon_z.
  auto high = scan;
  high[5].p.z() = 0.04;
  EXPECT_EQ(classify_floor(high, {}, FloorConfig{})[5], PointClass::kObstacle);
}

TEST(FloorClassifier, TheBandJustBelowTheFloorIsFloorWhereFlat) {
  // Between -below_floor (-5 cm) and -epsilon_z (-2.5 cm), flat: a floor
  // measured low (noise, a shallow dip), traversable.
  const auto scan = fan(2.0, [](int i) { return -0.035 + 0.003 * std::sin(i * 1.7); });
  const auto previous = fan(1.9, [](int i) { return -0.035 + 0.003 * std::cos(i * 2.3); });
  const auto classes = classify_floor(scan, previous, FloorConfig{});
  EXPECT_EQ(count(classes, PointClass::kFloor), static_cast<int>(scan.size()));
}

TEST(FloorClassifier, TheBandJustBelowTheFloorIsBelowFloorWhereSteep) {
  // Five beams 4 cm down a riser, 5 cm beyond where the previous scan met
  // the floor: the edge of a drop, not an obstacle at the measured spot.
  const auto previous = fan(1.45, [](int) { return 0.0; });
  const auto scan = fan(1.5, [](int i) { return std::abs(i) <= 2 ? -0.04 : 0.0; });
  const auto classes = classify_floor(scan, previous, FloorConfig{});
  for (int k = 28; k <= 32; ++k) EXPECT_EQ(classes[static_cast<std::size_t>(k)], PointClass::kBelowFloor) << k;
  EXPECT_EQ(classes[0], PointClass::kFloor);
}

TEST(FloorClassifier, BelowTheFloorAndMaxRange) {
  auto scan = fan(2.0, [](int i) { return i > 10 ? -0.18 : 0.0; });
  scan[0].max_range = true;
  const auto classes = classify_floor(scan, {}, FloorConfig{});
  EXPECT_EQ(classes[0], PointClass::kMaxRange);
  EXPECT_EQ(classes[50], PointClass::kBelowFloor);
  EXPECT_EQ(count(classes, PointClass::kBelowFloor), 20);
}

}  // namespace
}  // namespace perception
