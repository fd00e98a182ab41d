#pragma once
#include <vector>

#include "config/yaml_node.h"
#include "drivers/laser_scan.h"
#include "drivers/pose2d.h"
#include "perception/floor_classifier.h"
#include "perception/laser_projection.h"
#include "perception/virtual_map.h"

namespace perception {

// The virtual corridor (section 3.3): the heights the robot occupies.
struct Corridor {
  double max_height_m = 0.60;  // the robot's top (0.535 m) plus a margin (m)
};

struct VirtualMapsConfig {
  LaserMount mount;
  FloorConfig floor;
  Corridor corridor;
  MapConfig obstacle_map;  // the structure map shares aperture and resolution
  MapConfig structure_map;
};

// Reads a `virtual_maps:` mapping; every field optional and validated.
VirtualMapsConfig load_virtual_maps_config(const config::YamlNode& node);

// The obstacle and structure maps of the first paper's section 4, fed one
// pitched scan at a time with the odometry pose at the scan:
//  1. transformation by the pose shift since the previous scan (4.4.1),
//  2. removal of points transformed too often (4.4.2),
//  3. replacement by the scan's points (4.4.3): in the obstacle map the
//     nearest non-floor points inside the virtual corridor, plus an artificial
//     obstacle where a beam that ends below the floor crosses the floor plane
//     (4.2, descending stairs); in the structure map the farthest points,
//     max-range readings discarded (4.3).
class VirtualMaps {
 public:
  explicit VirtualMaps(const VirtualMapsConfig& config);

  void update(const drivers::LaserScan& scan, const drivers::Pose2D& odom);

  const VirtualMap& obstacles() const { return obstacles_; }
  const VirtualMap& structure() const { return structure_; }
  // The last scan's points (base_link) and their classes, for overlays.
  const std::vector<ScanPoint>& last_points() const { return previous_; }
  const std::vector<PointClass>& last_classes() const { return classes_; }
  const VirtualMapsConfig& config() const { return config_; }

 private:
  VirtualMapsConfig config_;
  VirtualMap obstacles_;
  VirtualMap structure_;
  bool has_previous_ = false;
  drivers::Pose2D previous_odom_;
  BeamDirections beams_;              // the scanner's beam directions, computed once
  std::vector<ScanPoint> previous_;  // the last scan, moved into the current base frame
  std::vector<ScanPoint> current_;   // the scan being added; storage reused
  std::vector<PointClass> classes_;
};

}  // namespace perception
