#pragma once
#include <cstdint>
#include <vector>

#include "perception/laser_projection.h"

namespace perception {

// What a beam's point is, for the virtual maps (first paper, section 4.2).
enum class PointClass : std::uint8_t {
  kFloor,       // traversable floor: kept out of the obstacle map
  kObstacle,    // anything else within range
  kBelowFloor,  // under the floor plane: a hole or a descending stair
  kMaxRange,    // no return
};

struct FloorConfig {
  double height_tolerance_m = 0.025;  // epsilon_z: floor points lie within +-this of z = 0 (m)
  double max_slope_rad = 0.35;        // a neighbour steeper than this (20 deg) ...
  double min_step_m = 0.03;           // ... and this much higher or lower marks an obstacle's edge (m)
  double min_baseline_m = 0.05;       // neighbours closer than this are skipped: range noise would fake slopes (m)
  double max_baseline_m = 0.30;       // neighbours farther than this say nothing about the point (m)
  double below_floor_m = 0.05;        // points lower than -this are below the floor (m)
  double drop_max_range_m = 1.5;      // a beam with no return that should have met the floor this near marks a drop (m)
  // Low objects (a book, a shoe, a cable): a point near floor height that
  // stands above a neighbour along its own scan by more than low_step_sigmas
  // standard deviations of the two points' height difference (range noise
  // through each beam's elevation: a floor point's height error is
  // range_sigma * sin(elevation)), and by at least min_low_step, is an
  // object's top edge. Along the scan only: its beams share one pitch, so an
  // error in the measured pitch does not fake a step. false: height alone
  // below epsilon_z, as before issue 16.
  bool low_objects = true;
  double range_sigma_m = 0.005;       // the scanner's 1-sigma range noise the threshold assumes (m): LMS 200, mm mode
  double low_step_sigmas = 6.0;       // how far above the noise a low step must stand (standard deviations): at 5, Gaussian tails made a phantom per ~100 s of scans
  double min_low_step_m = 0.008;      // never a lower step than this: floors are not flat to the millimetre (m)
  double low_baseline_m = 0.15;       // the low-object rule looks at neighbours at most this far away (m)
};

// Classifies the points of one pitched scan by their neighbourhood, after
// Wulf et al. as the first paper's section 4.2 does, rather than by height
// alone: a point near floor height is floor unless a neighbour along the scan
// or in the previous scan (same beam) rises or falls steeply by more than a
// step, as on an object's face, or unless it stands above a neighbour along
// the scan by more than the noise allows (a low object's top, lower than the
// height tolerance: the case the paper uses to motivate the neighbourhood).
// The foot of a 6.6 cm can stays an obstacle; range noise on the floor (a few
// mm of height) does not make one. `laser_height_m` is the scanner's height
// above the floor (base_link z of its mirror), for the beams' elevation.
// Points between -below_floor_m and -height_tolerance_m are judged the same
// way: floor where the neighbourhood is flat (noise, a shallow dip), below
// the floor where it is steep (a drop's edge or riser), never an obstacle
// at the measured spot, which lies below the floor plane the maps work in.
// `previous` may be empty (the first scan).
std::vector<PointClass> classify_floor(const std::vector<ScanPoint>& scan, const std::vector<ScanPoint>& previous,
                                       const FloorConfig& config, double laser_height_m);
// The same into `out`, its storage reused.
void classify_floor(const std::vector<ScanPoint>& scan, const std::vector<ScanPoint>& previous, const FloorConfig& config,
                    double laser_height_m, std::vector<PointClass>* out);

}  // namespace perception
