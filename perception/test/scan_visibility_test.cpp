#include "perception/scan_visibility.h"

#include <gtest/gtest.h>

#include "synthetic_scan.h"

namespace perception {
namespace {

using test::along_beam;
using test::kDeg;

struct Case {
  drivers::LaserScan scan = test::floor_scan(0.20);  // the floor meets the beams 1.8 m out and farther
  bool seen(const Eigen::Vector3d& p, double previous_pitch_rad = 0.17) const {
    return ScanVisibility(scan, LaserMount{}, previous_pitch_rad, 0.03).observed(p.x(), p.y(), p.z());
  }
};

TEST(ScanVisibility, APointInTheSweptBandIsSeenWhenItsBeamReachesItOrPastIt) {
  Case c;
  const Eigen::Vector3d p = along_beam(1.0, 10 * kDeg, 0.185);  // between the two scans' pitches
  EXPECT_TRUE(c.seen(p));  // the floor return lies beyond it: its place is free
  c.scan.ranges_m[test::beam_at(c.scan, 10 * kDeg)] = 0.98f;  // a return at the point itself
  EXPECT_TRUE(c.seen(p));
  c.scan.ranges_m[test::beam_at(c.scan, 10 * kDeg)] = 8.0f;  // no return at all
  EXPECT_TRUE(c.seen(p));
}

TEST(ScanVisibility, ANearerReturnOccludesThePoint) {
  Case c;
  c.scan.ranges_m[test::beam_at(c.scan, 10 * kDeg)] = 0.5f;
  EXPECT_FALSE(c.seen(along_beam(1.0, 10 * kDeg, 0.185)));
  c.scan.ranges_m[test::beam_at(c.scan, 10 * kDeg)] = 0.01f;  // an invalid reading says nothing either
  EXPECT_FALSE(c.seen(along_beam(1.0, 10 * kDeg, 0.185)));
}

TEST(ScanVisibility, PointsNoBeamSweptAreNotSeen) {
  const Case c;
  // Below the lowest beam since the previous scan (the blind zone in front),
  // and above the highest; half a beam spacing (0.5 deg) of margin.
  EXPECT_FALSE(c.seen(along_beam(0.6, 0.0, 0.45)));
  EXPECT_FALSE(c.seen(along_beam(1.0, 0.0, 0.17 - 0.6 * kDeg)));
  EXPECT_TRUE(c.seen(along_beam(1.0, 0.0, 0.17 - 0.4 * kDeg)));
  EXPECT_TRUE(c.seen(along_beam(1.0, 0.0, 0.20 + 0.4 * kDeg)));
  EXPECT_FALSE(c.seen(along_beam(1.0, 0.0, 0.20 + 0.6 * kDeg)));
  // Behind the 180 deg scanner, and beside it.
  EXPECT_FALSE(c.seen({-1.0, 0.3, 0.1}));
  EXPECT_FALSE(c.seen({0.12, 1.0, 0.357}));
  // Beyond the range, and nearer than the minimum.
  EXPECT_FALSE(c.seen(along_beam(8.5, 0.0, 0.185)));
  EXPECT_FALSE(c.seen(along_beam(0.04, 0.0, 0.185)));
  // A scan held level sweeps its own plane.
  Case level;
  level.scan = test::floor_scan(0.0);
  EXPECT_TRUE(level.seen(along_beam(2.0, 30 * kDeg, 0.0), 0.0));
  EXPECT_FALSE(level.seen(along_beam(2.0, 30 * kDeg, 2 * kDeg), 0.0));
}

TEST(ScanVisibility, APointOutsideANarrowerScansApertureIsNotSeen) {
  Case c;
  c.scan.angle_min_rad = -45 * kDeg;
  c.scan.ranges_m.resize(91, 8.0f);  // -45 to 45 deg
  EXPECT_TRUE(c.seen(along_beam(1.0, 40 * kDeg, 0.185)));
  EXPECT_FALSE(c.seen(along_beam(1.0, 60 * kDeg, 0.185)));
}

}  // namespace
}  // namespace perception
