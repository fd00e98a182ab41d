#pragma once
// Objects tracked in the odometry frame across stereo cycles, so that the
// viewpoint planner of paper 2 (sec. 5) chooses "the object closer to the
// robot" among everything it has seen, not only among what the 20 degree
// camera shows at one instant, and computes its goal from an estimate that
// grows as the robot sees more of the object.
//
// Each detection (perception::DetectedObject, base_link at the detection's
// odometry pose) becomes an observation: its footprint's outline in odom
// (DetectedObject::outline; its box's four corners for one made by hand; a
// box turned into another frame would grow by up to 41 % there, so views from
// other headings, a side seen while driving around, would inflate it), its height range, and where the robot saw it from. A detection joins
// the track whose box is nearest, if within association_distance; otherwise
// it starts a new track. A track is confirmed after confirm_observations
// detections (one noisy cluster is not an object); an unconfirmed track that
// is not seen again for forget_unconfirmed is dropped. Confirmed tracks are
// kept: what the camera no longer shows is still there (a robot that has
// turned away from an object has not made it vanish).
//
// The estimate in a frame (TrackExtent): the box, in that frame's axes, of the
// observations' outlines, each side trimmed of its most extreme trim_fraction
// of observations, at least one once there are three (stray stereo points in
// a few cycles must not grow the object for good). Observations made from
// beyond the object's back (in the frame) are left out: the goal is defined
// from the side the robot selected the object from, and the same object seen
// from the viewpoint, through drifted odometry, must not move the goal the
// robot has reached. Once there are three detections made while the robot
// was not turning, those made while turning are left out too: the fused
// cloud registers the last k stereo frames, and a turning robot smears an
// object across its view. Views accumulate: a side seen while driving
// past extends the box. When only faces toward the frame's
// origin were ever seen (every observation has depth_is_lower_bound and was
// made from within depth_view_change of the frame's bearing to the object)
// the depth is unknown; the estimate then takes the width as the depth, at
// most max_assumed_depth (a prior, about a cabinet's or a chair's depth: the
// paper has no estimate of the hidden depth; its d_c is the depth of the
// visible points) and marks it depth_assumed.
#include <Eigen/Core>
#include <array>
#include <deque>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "perception/object_detector.h"

namespace nav {

struct TrackerConfig {
  double association_distance_m = 0.2;  // a detection joins a track whose box is this close (m)
  int confirm_observations = 3;         // detections before a track counts (detections)
  double forget_unconfirmed_s = 2.0;    // an unconfirmed track unseen this long is dropped (s)
  // Observations kept per track (detections). When full and thin_when_full, every other one of
  // the older half goes: the views of every stretch of the track's history
  // stay, thinned with age. Keeping only the newest would forget the views
  // the target was selected from while the robot stands behind it, seeing
  // only its back, and the estimate would shrink to the back's fragment.
  int max_observations = 80;
  bool thin_when_full = false;  // false: the oldest goes instead (the default until the family passes with it)
  // Observations hold the detection's outline (true) or its box's four
  // corners (false). true since the viewpoint stack corrects its odometry
  // by the laser (nav/scan_localizer.h): with the drift, the outlines of
  // views from the sides landed beside the front's, and boxes hid it better.
  bool merge_outlines = true;
  // A detection cut by the view's side (a piece of something larger, maybe)
  // that reaches the floor and crosses the laser's plane stands on the floor
  // (grounded) only if the laser hits it across at least this much of it
  // (DetectedObject::laser_coverage): a table's side reaches the floor
  // through its legs, and the laser passes between them. Uncut detections
  // are not judged so (a chair stands on legs too), nor those without a
  // coverage (-1: no laser point on them yet, which is how the table's side
  // still wins in the first cycles; see issue 13's note). 0: any (the
  // default until the family passes with it).
  double min_laser_coverage = 0.0;
  // seen_whole and grounded hold when most detections were (true), or when
  // one was (false, the default until the family passes with it): a table
  // leg's detection, associated once with the table corner's track, made
  // the corner "whole" and "grounded" for good.
  bool by_majority = false;
  // The far side (x max in the frame) from the observations that saw the
  // depth (a side view, or a measured depth) when there are any (true), or
  // from all of them (false, the default until the family passes with it).
  bool far_side_from_depth_views = false;
  double depth_view_change_rad = 0.45;  // a view this far off the first bearing shows a side (rad)
  double trim_fraction = 0.1;           // each side of the estimate leaves out this share of observations (1)
  double max_assumed_depth_m = 0.5;     // an unseen depth is taken as the width, at most this (m)
  double floor_tolerance_m = 0.05;      // a box whose bottom is this near the floor stands on it (m)
  double still_turn_rate_radps = 0.15;  // detections made turning faster only count while there are < 3 others (rad/s)
};

// Reads a `tracker:` mapping; every field optional, unknown keys and values
// out of range rejected with file:line. Keys are the field names without the
// unit suffix.
TrackerConfig load_tracker_config(const config::YamlNode& node);

struct TrackObservation {
  std::vector<Eigen::Vector2d> outline;  // the detection's outline (or box corners) in odom (m)
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // its depth and width in base_link at detection (m)
  double min_z_m = 0.0;                    // its height range in base_link (m)
  double max_z_m = 0.0;
  Eigen::Vector2d seen_from = Eigen::Vector2d::Zero();  // the robot's odom position (m)
  bool depth_is_lower_bound = false;
  bool cut_side = false;
  bool laser_only = false;
  bool grounded = false;  // its box reaches down to the floor (within floor_tolerance)
  bool turning = false;  // the robot turned faster than still_turn_rate: the k registered clouds smear
};

struct Track {
  int id = 0;
  std::deque<TrackObservation> observations;  // at most max_observations, oldest first (thinned with age)
  int detections = 0;                          // all detections, also those dropped from the deque
  drivers::TimeNs first_seen_ns = 0;
  drivers::TimeNs last_seen_ns = 0;
  bool confirmed = false;
  bool seen_whole = false;     // some observation (most, with by_majority) was not cut by the view's side
  bool grounded = false;       // some observation (most, with by_majority) stood on the floor
  int whole_detections = 0;    // detections not cut by the view's side
  int grounded_detections = 0; // detections standing on the floor
  bool seen_by_camera = false; // some observation had camera points (its height is measured)
  int still_detections = 0;    // detections made while not turning
};

// A track's estimate in the axes of `frame` (a robot pose in odom).
struct TrackExtent {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // (m), in the frame
  Eigen::Vector2d max = Eigen::Vector2d::Zero();  // (m)
  double min_z_m = 0.0;
  double max_z_m = 0.0;
  bool depth_assumed = false;  // x extent from the width prior, see above
  Eigen::Vector2d centre() const { return 0.5 * (min + max); }
  Eigen::Vector3d size() const { return {max.x() - min.x(), max.y() - min.y(), max_z_m - min_z_m}; }
};
TrackExtent track_extent(const Track& track, const drivers::Pose2D& frame, const TrackerConfig& config);

// The estimate's middle in odom, with the axes of `frame` for the extent.
Eigen::Vector2d track_centre(const Track& track, const drivers::Pose2D& frame, const TrackerConfig& config);

// The horizontal distance from `from` (odom) to the track's box (m); 0 inside.
double track_distance(const Track& track, const Eigen::Vector2d& from);

class TargetTracker {
 public:
  explicit TargetTracker(TrackerConfig config = {}) : config_(config) {}

  // One cycle's detections, in base_link at `odom_at_detection`, and the
  // robot's turn rate then.
  void update(const std::vector<perception::DetectedObject>& objects, const drivers::Pose2D& odom_at_detection,
              drivers::TimeNs stamp_ns, double turn_rate_radps = 0.0);

  const std::vector<Track>& tracks() const { return tracks_; }
  const Track* find(int id) const;
  const TrackerConfig& config() const { return config_; }

 private:
  TrackerConfig config_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace nav
