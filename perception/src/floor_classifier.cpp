#include "perception/floor_classifier.h"

#include <algorithm>
#include <cmath>

namespace perception {
namespace {

// Slope between two points, or a negative value when they are too close or
// too far apart to tell, or differ in height by less than a step.
double slope(const ScanPoint& a, const ScanPoint& b, const FloorConfig& c) {
  if (b.max_range) return -1.0;
  const double dx = a.p.x() - b.p.x(), dy = a.p.y() - b.p.y();
  const double vertical = std::fabs(a.p.z() - b.p.z());
  const double horizontal = std::sqrt(dx * dx + dy * dy);
  const double distance = std::sqrt(dx * dx + dy * dy + vertical * vertical);
  if (distance < c.min_baseline_m || distance > c.max_baseline_m || vertical < c.min_step_m) return -1.0;
  return std::atan2(vertical, horizontal);
}

// The first point along the scan from i in direction `step` that lies
// min_m..max_m from it, or null when a point without a return or one beyond
// max_m comes first.
const ScanPoint* next_along_scan(const std::vector<ScanPoint>& scan, std::size_t i, int step, double min_m, double max_m) {
  for (long j = static_cast<long>(i) + step; j >= 0 && j < static_cast<long>(scan.size()); j += step) {
    const ScanPoint& q = scan[static_cast<std::size_t>(j)];
    if (q.max_range) return nullptr;
    const double d = (q.p - scan[i].p).norm();
    if (d > max_m) return nullptr;
    if (d >= min_m) return &q;
  }
  return nullptr;
}

// The slope to the nearest neighbour along the scan in direction `step` that
// is at least the minimum baseline away.
double slope_along_scan(const std::vector<ScanPoint>& scan, std::size_t i, int step, const FloorConfig& c) {
  const ScanPoint* q = next_along_scan(scan, i, step, c.min_baseline_m, c.max_baseline_m);
  return q ? slope(scan[i], *q, c) : -1.0;
}

// The standard deviation of a floor point's height from range noise alone.
double height_sigma(const ScanPoint& q, const FloorConfig& c, double laser_height_m) {
  const double sin_elevation = q.range_m > 0 ? std::fabs(laser_height_m - q.p.z()) / q.range_m : 1.0;
  return c.range_sigma_m * std::min(1.0, sin_elevation);
}

// Whether a neighbour along the scan, min_baseline..low_baseline away and
// itself near floor height, lies lower than point i by more than the noise
// allows: i is the top of a low object.
bool above_a_neighbour(const std::vector<ScanPoint>& scan, std::size_t i, int step, const FloorConfig& c, double laser_height_m) {
  const ScanPoint& p = scan[i];
  const ScanPoint* q = next_along_scan(scan, i, step, c.min_baseline_m, c.low_baseline_m);
  if (q == nullptr || std::fabs(q->p.z()) > c.height_tolerance_m) return false;  // not floor: the slope rule's business
  const double sp = height_sigma(p, c, laser_height_m), sq = height_sigma(*q, c, laser_height_m);
  const double threshold = std::max(c.min_low_step_m, c.low_step_sigmas * std::sqrt(sp * sp + sq * sq));
  return p.p.z() - q->p.z() > threshold;
}

}  // namespace

std::vector<PointClass> classify_floor(const std::vector<ScanPoint>& scan, const std::vector<ScanPoint>& previous,
                                       const FloorConfig& c, double laser_height_m) {
  std::vector<PointClass> out;
  classify_floor(scan, previous, c, laser_height_m, &out);
  return out;
}

void classify_floor(const std::vector<ScanPoint>& scan, const std::vector<ScanPoint>& previous, const FloorConfig& c,
                    double laser_height_m, std::vector<PointClass>* classes) {
  std::vector<PointClass>& out = *classes;
  out.assign(scan.size(), PointClass::kObstacle);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const ScanPoint& p = scan[i];
    if (p.max_range) {
      out[i] = PointClass::kMaxRange;
      continue;
    }
    if (p.p.z() < -c.below_floor_m) {
      out[i] = PointClass::kBelowFloor;
      continue;
    }
    if (p.p.z() > c.height_tolerance_m) continue;  // above the floor: an obstacle
    // Near floor height or in the band just below it: the neighbourhood
    // decides (section 4.2).
    double steepest = -1.0;
    steepest = std::max(steepest, slope_along_scan(scan, i, -1, c));
    steepest = std::max(steepest, slope_along_scan(scan, i, +1, c));
    if (i < previous.size()) steepest = std::max(steepest, slope(p, previous[i], c));
    const bool flat = steepest <= c.max_slope_rad;
    // Only a flat point's class hangs on it (a steep one is no floor either way).
    const bool low_top = flat && c.low_objects && p.p.z() >= -c.height_tolerance_m &&
                         (above_a_neighbour(scan, i, -1, c, laser_height_m) || above_a_neighbour(scan, i, +1, c, laser_height_m));
    if (flat && !low_top) out[i] = PointClass::kFloor;
    else if (p.p.z() < -c.height_tolerance_m) out[i] = PointClass::kBelowFloor;  // a drop's edge, not an obstacle here
  }
}

}  // namespace perception
