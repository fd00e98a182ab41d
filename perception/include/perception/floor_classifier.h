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
};

// Classifies the points of one pitched scan by their neighbourhood, after
// Wulf et al. as the first paper's section 4.2 does, rather than by height
// alone: a point near floor height is floor unless a neighbour along the scan
// or in the previous scan (same beam) rises or falls steeply by more than a
// step, as on an object's face. The foot of a 6.6 cm can stays an obstacle;
// range noise on the floor (a few mm of height) does not make one.
// Points between -below_floor_m and -height_tolerance_m are judged the same
// way: floor where the neighbourhood is flat (noise, a shallow dip), below
// the floor where it is steep (a drop's edge or riser), never an obstacle
// at the measured spot, which lies below the floor plane the maps work in.
// `previous` may be empty (the first scan).
std::vector<PointClass> classify_floor(const std::vector<ScanPoint>& scan, const std::vector<ScanPoint>& previous,
                                       const FloorConfig& config);
// The same into `out`, its storage reused.
void classify_floor(const std::vector<ScanPoint>& scan, const std::vector<ScanPoint>& previous, const FloorConfig& config,
                    std::vector<PointClass>* out);

}  // namespace perception
