#pragma once
// Wheel odometry corrected by the level laser: each scan is matched against
// the outline the earlier scans drew (scan-to-map, point-to-line ICP in x,
// y and yaw), and the match's correction of the odometry pose is kept as a
// map <- odom transform, as a ROS localizer publishes map -> odom.
//
// Why: the second paper's system navigates on odometry alone (sec. 4: "the
// local planner ... use[s] odometry to estimate robot position"), and its
// sec. 6 blames odometry error for misaligned data. Going round an object
// to the viewpoint behind it, the Pioneer's wheels (0.4 % scale error each,
// sim's default) turned the odometry 0.11 rad and put it 0.23 m to the side
// over 6 m (viewpoint_cabinet_2m6): the views of the object from its sides
// then land beside those from the front, the estimate grows, the goal moves
// out, and the robot stops where its odometry, not the world, says the
// viewpoint is. The first paper corrects its odometric pose shifts the same
// way, by matching scans (sec. 4, on the maps' transformation, and sec. 6,
// 3DOF-SLAM on range scans). A deviation from paper 2, in docs/viewpoint.md.
//
// The map frame is the odometry's at the first scan (the start pose), and
// the outline keeps the first point seen in each cell, so what was seen
// first, with the least drift, anchors what comes later. A direction the
// scan does not constrain (along the only wall in view) is not corrected:
// the system's eigenvalues below min_information are left out of the step
// (Zhang, Kaess and Singh, "On degeneracy of optimization-based state
// estimation problems", ICRA 2016).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/laser_scan.h"
#include "drivers/pose2d.h"
#include "perception/laser_projection.h"

namespace nav {

struct ScanLocalizerConfig {
  bool enabled = true;
  double max_range_m = 6.0;           // farther returns are neither matched nor drawn (m)
  double cell_m = 0.03;               // a scan's point joins the outline only this far from every point in it (an unmatched scan's also max_correspondence from what was drawn before) (m)
  double max_correspondence_m = 0.1;  // a scan point pairs with an outline point this near (m)
  double huber_m = 0.02;              // residuals beyond this weigh less (Huber) (m)
  int min_pairs = 8;                  // fewer pairs: the scan corrects nothing (points)
  int max_iterations = 8;             // Gauss-Newton steps per scan (iterations)
  // A direction of the step (x, y, yaw at 1 m) is estimated only where the
  // pairs give at least this much information (about this many points on
  // a line across it). At 1, a corridor's along-wall direction, held only
  // by the odd point near a wall's end once a blocker had gone, wandered
  // 1.3 cm a cycle and DWA gave up (Goal.AMomentarilyBlockedGoalIsReachedAfterReplanning).
  double min_information = 3.0;       // (points)
  double max_step_m = 0.05;           // a scan correcting the pose more than this is not believed (m)
  double max_step_rad = 0.05;         // ... or turning it more (rad)
  std::size_t max_outline_points = 20000;  // the outline stops growing here (points)
};

// Reads a `localizer:` mapping; every field optional, unknown keys and values
// out of range rejected with file:line.
ScanLocalizerConfig load_scan_localizer_config(const config::YamlNode& node);

// What one scan did.
struct ScanMatch {
  bool matched = false;             // the correction was updated from it
  int pairs = 0;                    // scan points paired with the outline (points)
  double rms_m = 0.0;               // their point-to-line residual after the match (m)
  drivers::Pose2D step;             // how far the match moved the pose (m, rad; in the map frame)
  std::size_t added = 0;            // points it added to the outline
};

class ScanLocalizer {
 public:
  ScanLocalizer(const ScanLocalizerConfig& config, const perception::LaserMount& mount);

  // map <- odom: the corrected pose is correction() composed with odometry's.
  const drivers::Pose2D& correction() const { return correction_; }
  drivers::Pose2D corrected(const drivers::Pose2D& odom) const;

  // One scan, with the odometry pose at its centre beam: matched against the
  // outline (when there is one to match), then its new points drawn into it.
  // A scan that is not level (|pitch| > 1 deg) hits the floor and is skipped.
  ScanMatch add_scan(const drivers::LaserScan& scan, const drivers::Pose2D& odom);

  std::size_t outline_points() const { return outline_.size(); }
  const ScanLocalizerConfig& config() const { return config_; }

 private:
  struct OutlinePoint {
    Eigen::Vector2d p;  // (m, map)
    Eigen::Vector2d n;  // unit normal of the surface there
  };
  struct ScanPoint2 {
    Eigen::Vector2d p;  // (m, base_link)
    Eigen::Vector2d n;  // unit normal, or zero when the neighbours give none
  };
  void scan_points(const drivers::LaserScan& scan, std::vector<ScanPoint2>* out);
  // The nearest outline point within `within_m` of x among the first `among` drawn.
  const OutlinePoint* nearest(const Eigen::Vector2d& x, double within_m, std::size_t among = SIZE_MAX) const;
  ScanMatch match(const std::vector<ScanPoint2>& points, drivers::Pose2D* pose) const;
  std::size_t draw(const std::vector<ScanPoint2>& points, const drivers::Pose2D& pose, double apart_m);
  std::int64_t bucket_of(const Eigen::Vector2d& p) const;

  ScanLocalizerConfig config_;
  perception::LaserMount mount_;
  perception::BeamDirections directions_;
  std::vector<perception::ScanPoint> projected_;
  std::vector<ScanPoint2> points_;  // the scan being added (storage kept from scan to scan)
  drivers::Pose2D correction_;
  std::vector<OutlinePoint> outline_;
  // Outline points by square of max_correspondence_m: a query looks at 3 x 3.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> buckets_;
};

}  // namespace nav
