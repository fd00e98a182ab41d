// VirtualMaps::update on synthetic pitched scans: which old points a scan
// removes (section 4.4.2 as deviated), and the artificial obstacles of drops
// (section 4.2).
#include "perception/virtual_maps.h"

#include <gtest/gtest.h>

#include "synthetic_scan.h"

namespace perception {
namespace {

using test::along_beam;
using test::kDeg;

VirtualMapsConfig forgetting_after(int n) {
  VirtualMapsConfig c;
  c.obstacle_map.max_transformations = n;
  c.structure_map.max_transformations = n;
  return c;
}

// The mirror-frame pitch and yaw of a base_link point, and its range.
struct BeamTo {
  double pitch_rad, yaw_rad, range_m;
  explicit BeamTo(const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - LaserMount{}.translation;
    pitch_rad = std::atan2(-d.z(), d.x());
    yaw_rad = std::atan2(d.y(), std::hypot(d.x(), d.z()));
    range_m = d.norm();
  }
};

// A scan at `pitch` whose beams all read `range_m` (no return by default).
drivers::LaserScan scan_at(double pitch_rad, float range_m = 8.0f) {
  drivers::LaserScan s = test::floor_scan(pitch_rad);
  s.ranges_m.assign(s.ranges_m.size(), range_m);
  return s;
}

// A scan aimed at `p` (base_link) whose only return is `p`.
drivers::LaserScan scan_of(const Eigen::Vector3d& p) {
  const BeamTo beam(p);
  drivers::LaserScan s = scan_at(beam.pitch_rad);
  s.ranges_m[test::beam_at(s, beam.yaw_rad)] = static_cast<float>(beam.range_m);
  return s;
}

// An obstacle measured by one beam of a scan aimed at it; the robot then
// drives 1 mm forward per scan, so every later scan transforms the map.
struct Driving {
  VirtualMaps maps;
  double x_m = 0.0;  // odometry
  explicit Driving(int n) : maps(forgetting_after(n)) {}
  void see(drivers::LaserScan scan) {
    maps.update(scan, {x_m, 0.0, 0.0});
    x_m += 0.001;
  }
  const MapPoint& toward(const Eigen::Vector3d& p) const { return maps.obstacles().at(maps.obstacles().bin_of(std::atan2(p.y(), p.x()))); }
};

TEST(VirtualMapsExpiry, APointInTheBlindZoneSurvivesTenTimesN) {
  // A can's top 1 m ahead, 8 cm up, seen at 17.5 deg down; then the servo
  // nods between 0 and 11.5 deg only: the point lies below the lowest beam.
  Driving d(20);
  const Eigen::Vector3d can(1.0, 0.0, 0.08);
  const BeamTo beam(can);
  drivers::LaserScan first = test::floor_scan(beam.pitch_rad);
  first.ranges_m[test::beam_at(first, 0.0)] = static_cast<float>(beam.range_m);
  d.see(first);
  ASSERT_FALSE(d.toward(can).dummy);
  for (int k = 1; k <= 200; ++k) d.see(test::floor_scan(0.2 * std::fabs(std::sin(k * 0.1))));
  const MapPoint& p = d.toward(can);
  ASSERT_FALSE(p.dummy) << "forgotten though no beam could see it";
  EXPECT_EQ(p.transformations, 200);
  EXPECT_NEAR(p.x_m, 1.0 - 0.2, 1e-3);
  EXPECT_NEAR(p.z_m, 0.08, 1e-3);
}

TEST(VirtualMapsExpiry, AnInViewPointWhosePlaceIsSeenFreeExpiresAfterN) {
  // An open drawer's edge 1.5 m ahead, 0.5 m up; then gone: every scan's
  // beam at it returns nothing (section 4.4.2's dynamic obstacle).
  Driving d(20);
  const Eigen::Vector3d drawer(1.5, 0.0, 0.5);
  d.see(scan_of(drawer));
  ASSERT_EQ(d.maps.obstacles().measured(), 1);
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector3d now(1.5 - 0.001 * k, 0.0, 0.5);
    d.see(scan_at(BeamTo(now).pitch_rad));
  }
  ASSERT_EQ(d.maps.obstacles().measured(), 1);  // 20 transformations: not yet
  EXPECT_EQ(d.toward(drawer).transformations, 20);
  d.see(scan_at(BeamTo(Eigen::Vector3d(1.479, 0.0, 0.5)).pitch_rad));
  EXPECT_EQ(d.maps.obstacles().measured(), 0);  // the 21st: seen free, forgotten
}

TEST(VirtualMapsExpiry, AnOccludedPointSurvives) {
  // A point 20 deg left of the mirror's axis; something nearer on the same
  // beam (in another bin of the base-centred map) hides it from then on.
  Driving d(10);
  Eigen::Vector3d point(1.44, 0.479, 0.5);
  d.see(scan_of(point));
  const VirtualMap& o = d.maps.obstacles();
  ASSERT_EQ(o.measured(), 1);
  const MapPoint& stored = d.toward(point);
  point = {stored.x_m, stored.y_m, stored.z_m};  // where the beam put it, to aim at it exactly
  for (int k = 1; k <= 100; ++k) {
    point.x() -= 0.001;
    const BeamTo beam(point);
    drivers::LaserScan s = scan_at(beam.pitch_rad);
    const std::size_t i = test::beam_at(s, beam.yaw_rad);
    s.ranges_m[i] = 0.5f;
    d.see(s);
    const Eigen::Vector3d occluder = along_beam(0.5, test::beam_yaw(s, i), beam.pitch_rad);
    ASSERT_NE(o.bin_of(std::atan2(occluder.y(), occluder.x())), o.bin_of(std::atan2(point.y(), point.x())))
        << "the occluder must not share the point's bin";
  }
  const MapPoint& p = d.toward(point);
  ASSERT_FALSE(p.dummy) << "forgotten though hidden";
  EXPECT_EQ(p.transformations, 100);
  EXPECT_NEAR(p.x_m, point.x(), 2e-3);
}

TEST(VirtualMapsDrops, ABeamPitchedDownWithNoReturnMarksWhereItWouldHaveMetTheFloor) {
  // 23 deg down and nothing comes back: the floor has ended (a stairwell
  // deeper than the range). Within 1.5 m of the mirror the floor would have
  // answered, so the crossing is an artificial obstacle; beyond, silence
  // says nothing.
  VirtualMaps maps{VirtualMapsConfig{}};
  maps.update(scan_at(0.4), {});
  const VirtualMap& o = maps.obstacles();
  const MapPoint& ahead = o.at(o.bin_of(0.0));
  ASSERT_FALSE(ahead.dummy);
  const double crossing = 0.357 / std::sin(0.4);  // range to the floor plane (m)
  EXPECT_NEAR(ahead.x_m, 0.12 + crossing * std::cos(0.4), 1e-3);
  EXPECT_NEAR(ahead.z_m, 0.0, 1e-9);  // on the floor plane
  EXPECT_FALSE(o.at(o.bin_of(45 * kDeg)).dummy);   // crossing 1.30 m out
  EXPECT_TRUE(o.at(o.bin_of(60 * kDeg)).dummy);    // 1.83 m: beyond drop_max_range
  EXPECT_EQ(maps.structure().measured(), 0);       // and max range is no structure (section 4.3)
  // Looking up, or too close to measure: no drop.
  VirtualMaps up{VirtualMapsConfig{}};
  up.update(scan_at(-0.1), {});
  up.update(scan_at(0.4, 0.01f), {});
  EXPECT_EQ(up.obstacles().measured(), 0);
}

TEST(VirtualMapsDrops, AFloorThatAnswersIsNoDrop) {
  VirtualMaps maps{VirtualMapsConfig{}};
  for (int k = 0; k < 30; ++k) maps.update(test::floor_scan(-0.17 + 0.025 * k), {});
  EXPECT_EQ(maps.obstacles().measured(), 0);
}

}  // namespace
}  // namespace perception
