#pragma once
#include <string>
#include <vector>

#include "drivers/sim_time.h"

namespace drivers {

// One sweep of a 2D laser range finder on a pitching mount (first paper,
// sections 2 and 3.3). Beam i points at angle_min_rad + i * angle_increment_rad
// in the scan plane of `frame`; the plane is pitched by pitch_rad about the
// mount's y axis (positive tilts the beams down, equation 3).
struct LaserScan {
  TimeNs stamp_ns = 0;                // time of the first beam (ns)
  std::string frame = "laser";        // the scanner's frame (x forward, z up at pitch 0)
  double angle_min_rad = 0.0;         // angle of beam 0, CCW from x (rad)
  double angle_increment_rad = 0.0;   // between consecutive beams (rad)
  TimeNs time_increment_ns = 0;       // between consecutive beams' measurements (ns)
  TimeNs scan_time_ns = 0;            // between consecutive scans (ns)
  double range_min_m = 0.0;           // readings below are invalid (m)
  double range_max_m = 0.0;           // the mode's maximum; a reading equal to it means no return (m)
  double pitch_rad = 0.0;             // servo encoder reading for this scan, taken with the centre beam (rad)
  std::vector<float> ranges_m;        // one per beam (m)
};

// The time of the scan's centre beam (ns). A scan is projected with one
// pitch and one base pose (equation 3 has no time in it); the pitch is read
// with the centre beam, and the pose taken at the same instant is at most
// half a sweep (3.3 ms) from any beam's, where the scan's first-beam stamp
// would be a whole sweep off for the last beam.
inline TimeNs scan_middle_ns(const LaserScan& scan) {
  const auto beams = static_cast<TimeNs>(scan.ranges_m.size());
  return beams > 0 ? scan.stamp_ns + scan.time_increment_ns * ((beams - 1) / 2) : scan.stamp_ns;
}

// Where the nodding servo should sweep: between pitch_min and pitch_max at
// `rate` per scan (section 3.3: the area of interest and the pitch rate).
struct ServoCommand {
  TimeNs stamp_ns = 0;                 // when issued (ns)
  std::string frame = "laser_mount";   // the servo's frame
  double pitch_min_rad = 0.0;          // upper edge of the area of interest (rad; negative looks up)
  double pitch_max_rad = 0.0;          // lower edge (rad; positive looks down)
  double rate_rad_per_scan = 0.0;      // pitch change per scan period (rad); 0 holds the pitch
};

}  // namespace drivers
