#include "perception/floor_classifier.h"

#include <gtest/gtest.h>

#include <cmath>

namespace perception {
namespace {

constexpr double kLaserHeight = 0.357;  // the Pioneer's LMS mirror above the floor (m)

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
  // 3 mm of height error, three times what the LMS's 5 mm of range noise
  // gives at 2 m, and 4 mm between scans: floor.
  const auto scan = fan(2.0, [](int i) { return 0.003 * std::sin(i * 1.7); });
  const auto previous = fan(1.9, [](int i) { return 0.004 * std::cos(i * 2.3); });
  FloorConfig with_low;
  with_low.low_objects = true;
  const auto classes = classify_floor(scan, previous, with_low, kLaserHeight);
  EXPECT_EQ(count(classes, PointClass::kFloor), static_cast<int>(scan.size()));
  // An uneven floor (5 mm waves) is floor once the step the rule allows is raised to suit it.
  const auto uneven = fan(2.0, [](int i) { return 0.005 * std::sin(i * 1.7); });
  FloorConfig tolerant;
  tolerant.low_objects = true;
  tolerant.min_low_step_m = 0.015;
  EXPECT_EQ(count(classify_floor(uneven, previous, tolerant, kLaserHeight), PointClass::kFloor), static_cast<int>(uneven.size()));
}

TEST(FloorClassifier, ALowObjectBelowTheHeightToleranceIsAnObstacle) {
  // A 1.7 cm book 1 m ahead, 11 beams wide: its top lies within epsilon_z
  // (2.5 cm), where height alone calls it floor (section 4.2's motivation).
  // Its edges stand above the floor beside them by more than six times the noise.
  FloorConfig c;
  c.low_objects = true;
  const auto book = fan(1.0, [](int i) { return std::abs(i) <= 5 ? 0.017 : 0.0; });
  FloorConfig height_only;
  height_only.low_objects = false;
  EXPECT_EQ(classify_floor(book, {}, height_only, kLaserHeight)[30 - 5], PointClass::kFloor);  // the rule off: height alone
  const auto classes = classify_floor(book, {}, c, kLaserHeight);
  EXPECT_EQ(classes[30 - 5], PointClass::kObstacle);
  EXPECT_EQ(classes[30 + 5], PointClass::kObstacle);
  EXPECT_EQ(classes[30 - 6], PointClass::kFloor);  // the floor beside it stays floor
  EXPECT_EQ(classes[0], PointClass::kFloor);
  // Within the noise the same shape is floor: 4 mm at 1 m (a floor point's height error: 1.7 mm).
  const auto flat = fan(1.0, [](int i) { return std::abs(i) <= 5 ? 0.004 : 0.0; });
  EXPECT_EQ(count(classify_floor(flat, {}, c, kLaserHeight), PointClass::kFloor), static_cast<int>(flat.size()));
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
  const auto classes = classify_floor(scan, with_top, FloorConfig{}, kLaserHeight);
  EXPECT_EQ(classes[30], PointClass::kObstacle);
  EXPECT_EQ(classes[0], PointClass::kFloor);
  // Height alone decides above epsilon_z.
  auto high = scan;
  high[5].p.z() = 0.04;
  EXPECT_EQ(classify_floor(high, {}, FloorConfig{}, kLaserHeight)[5], PointClass::kObstacle);
}

TEST(FloorClassifier, TheBandJustBelowTheFloorIsFloorWhereFlat) {
  // Between -below_floor (-5 cm) and -epsilon_z (-2.5 cm), flat: a floor
  // measured low (noise, a shallow dip), traversable.
  const auto scan = fan(2.0, [](int i) { return -0.035 + 0.003 * std::sin(i * 1.7); });
  const auto previous = fan(1.9, [](int i) { return -0.035 + 0.003 * std::cos(i * 2.3); });
  const auto classes = classify_floor(scan, previous, FloorConfig{}, kLaserHeight);
  EXPECT_EQ(count(classes, PointClass::kFloor), static_cast<int>(scan.size()));
}

TEST(FloorClassifier, TheBandJustBelowTheFloorIsBelowFloorWhereSteep) {
  // Five beams 4 cm down a riser, 5 cm beyond where the previous scan met
  // the floor: the edge of a drop, not an obstacle at the measured spot.
  const auto previous = fan(1.45, [](int) { return 0.0; });
  const auto scan = fan(1.5, [](int i) { return std::abs(i) <= 2 ? -0.04 : 0.0; });
  const auto classes = classify_floor(scan, previous, FloorConfig{}, kLaserHeight);
  for (int k = 28; k <= 32; ++k) EXPECT_EQ(classes[static_cast<std::size_t>(k)], PointClass::kBelowFloor) << k;
  EXPECT_EQ(classes[0], PointClass::kFloor);
}

TEST(FloorClassifier, BelowTheFloorAndMaxRange) {
  auto scan = fan(2.0, [](int i) { return i > 10 ? -0.18 : 0.0; });
  scan[0].max_range = true;
  const auto classes = classify_floor(scan, {}, FloorConfig{}, kLaserHeight);
  EXPECT_EQ(classes[0], PointClass::kMaxRange);
  EXPECT_EQ(classes[50], PointClass::kBelowFloor);
  EXPECT_EQ(count(classes, PointClass::kBelowFloor), 20);
}

}  // namespace
}  // namespace perception
