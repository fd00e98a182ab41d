#pragma once
#include <vector>

#include "drivers/laser_scan.h"
#include "perception/laser_projection.h"

namespace perception {

// Which places one pitched scan could have observed, for the removal of
// obsolete points (first paper, sec. 4.4.2, as this project deviates from
// it): a stored point may be forgotten only once a beam could have seen it
// again. The paper forgets every point after N transformations, expecting
// static obstacles to be "immediately measured again"; that fails for
// points the nodding scanner cannot reach any more (too close, below the
// lowest beam, behind the 180 deg scanner, beyond its range), and the map
// empties in front of a can or a stair edge the robot stands at (issue 12).
//
// A point p (base_link) counts as observed by the scan when, seen from the
// mirror centre t_s (equation 3):
//  - its elevation lies in the pitch interval swept since the previous
//    scan (the previous and this scan's pitch readings, widened by half a
//    beam spacing so that a scanner held level still sweeps its plane);
//    eq. (3) tilts a beam at pitch phi to z = -sin(phi) x, so a point's
//    pitch is atan2(-(p - t_s).z, (p - t_s).x), positive below the mirror;
//  - its bearing in the pitched plane falls on one of the scan's beams;
//  - it lies within the scan's valid range;
//  - that beam reached it or went past it: no return, or a return at most
//    `occlusion_margin_m` nearer than the point. A nearer return hides the
//    point (occluded: not observed); an invalid (too close) reading says
//    nothing.
class ScanVisibility {
 public:
  // `scan` must outlive the object: its ranges are read, not copied.
  ScanVisibility(const drivers::LaserScan& scan, const LaserMount& mount, double previous_pitch_rad,
                 double occlusion_margin_m);

  // Whether a beam of the scan could have re-observed the point (base_link, m).
  bool observed(double x_m, double y_m, double z_m) const;

 private:
  const drivers::LaserScan* scan_;
  Eigen::Vector3d origin_;           // t_s: the mirror centre in base_link (m)
  double tan_low_, tan_high_;        // tan of the swept pitch interval's ends (rad -> 1)
  double margin_m_;                  // occlusion margin (m)
};

}  // namespace perception
