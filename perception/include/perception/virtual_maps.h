#pragma once
#include <cstdint>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/laser_scan.h"
#include "drivers/pose2d.h"
#include "perception/floor_classifier.h"
#include "perception/laser_projection.h"
#include "perception/scan_visibility.h"
#include "perception/virtual_map.h"

namespace perception {

// The virtual corridor (section 3.3): the heights the robot occupies.
struct Corridor {
  double max_height_m = 0.60;  // the robot's top (0.535 m) plus a margin (m)
};

// Which old points a scan removes (section 4.4.2 as deviated: ScanVisibility).
struct ExpiryConfig {
  double occlusion_margin_m = 0.03;  // a return this much nearer than a stored point hides it (m): 6 sigma of range noise
};

struct VirtualMapsConfig {
  LaserMount mount;
  FloorConfig floor;
  Corridor corridor;
  ExpiryConfig expiry;
  MapConfig obstacle_map;  // the structure map shares aperture and resolution
  MapConfig structure_map;
};

// Reads a `virtual_maps:` mapping; every field optional and validated.
VirtualMapsConfig load_virtual_maps_config(const config::YamlNode& node);

// The obstacle and structure maps of the first paper's section 4, fed one
// pitched scan at a time with the odometry pose at the scan (its centre
// beam: drivers::pose_at at drivers::scan_middle_ns):
//  1. transformation by the pose shift since the previous scan (4.4.1),
//  2. removal of points transformed too often, among those this scan could
//     have re-observed only (4.4.2, deviated: ScanVisibility),
//  3. replacement by the scan's points (4.4.3): in the obstacle map the
//     nearest non-floor points inside the virtual corridor, plus artificial
//     obstacles on the floor plane (4.2, descending stairs) where a beam that
//     ends below the floor crosses it, and where a beam pitched down that
//     should have met the floor within FloorConfig::drop_max_range_m
//     returned nothing (a drop too deep to measure); in the structure map
//     the farthest points, max-range readings discarded (4.3).
class VirtualMaps {
 public:
  explicit VirtualMaps(const VirtualMapsConfig& config);

  void update(const drivers::LaserScan& scan, const drivers::Pose2D& odom);

  const VirtualMap& obstacles() const { return obstacles_; }
  const VirtualMap& structure() const { return structure_; }
  // The pose shift the last update applied (zero for the first), and how
  // many updates there have been.
  const PoseShift& last_shift() const { return last_shift_; }
  std::int64_t updates() const { return updates_; }
  // The last scan's points (base_link) and their classes, for overlays.
  const std::vector<ScanPoint>& last_points() const { return previous_; }
  const std::vector<PointClass>& last_classes() const { return classes_; }
  const VirtualMapsConfig& config() const { return config_; }

 private:
  VirtualMapsConfig config_;
  VirtualMap obstacles_;
  VirtualMap structure_;
  void insert_scan(const drivers::LaserScan& scan);
  bool has_previous_ = false;
  drivers::Pose2D previous_odom_;
  double previous_pitch_rad_ = 0.0;  // the previous scan's pitch: the interval swept starts there
  PoseShift last_shift_;
  std::int64_t updates_ = 0;
  BeamDirections beams_;              // the scanner's beam directions, computed once
  std::vector<ScanPoint> previous_;  // the last scan, moved into the current base frame
  std::vector<ScanPoint> current_;   // the scan being added; storage reused
  std::vector<PointClass> classes_;
};

}  // namespace perception
