#pragma once
// Walls out of the detector's cloud (internal to perception/src).
//
// Paper 2, section 3.3 removes "the dominant plane" (the floor) and then
// clusters. In a room an object that stands against a wall touches it: its
// top face, seen from above, runs into the wall's points, and the laser's
// line along the wall joins the two into one cluster longer than max_size,
// so the object is never a target (issue 13's box against a wall). Before
// clustering, this removes the points of every wall: a vertical plane on
// which the level laser's points form one run at least min_length long.
// A run may have gaps of at most max_gap where the laser saw nothing (its
// beams' spacing at a grazing angle), and any gap where it saw something
// nearer than the line all along it (an object in front of the wall hides
// it: no stretch longer than max_gap left unexplained); a gap
// through which the laser sees beyond the line is a real end, so two boxes
// whose faces happen to be collinear do not make a wall. Removed are the
// points within `band` of the plane, which grows with the squared range as
// stereo depth noise does (band_m + band_growth * r^2), along the run's
// extent. Deterministic: the line hypotheses are pairs of laser points a
// fixed number apart in bearing order, not random draws.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace perception::detail {

struct WallRemovalConfig {
  double min_length_m = 1.2;     // a shorter straight run is not a wall (m); above max_size, as no target is that wide
  double inlier_m = 0.03;        // a laser point within this of the line is on it (m)
  double max_gap_m = 0.2;        // an unexplained gap longer than this ends a run (m)
  double band_m = 0.03;          // points within this of the plane (plus the growth) are removed (m)
  double band_growth_per_m2 = 0.011;  // band growth with squared range from the laser, about 4 sigma of stereo depth (1/m)
  int max_walls = 4;             // walls sought per cycle (walls)
  int hypotheses = 100;          // line hypotheses per wall sought (lines)
};

struct WallRemovalResult {
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud;  // the input without the walls' points
  int walls = 0;                                  // walls removed (walls)
};

// `cloud` in base_link, floor already removed; `origin` the laser's position
// in base_link's x, y (m).
WallRemovalResult remove_walls(const pcl::PointCloud<pcl::PointXYZRGB>& cloud, const Eigen::Vector2d& origin,
                               const WallRemovalConfig& config);

}  // namespace perception::detail
