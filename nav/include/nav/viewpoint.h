#pragma once
// Viewpoint planning: section 5 of the second paper ("A Viewpoint Planning
// and Navigation Algorithm for Mobile Robots using Depth Images").
//
// Target: among the detected objects whose bounding box fits the configured
// size range ("dimensions: the object selected must have dimensions in
// ranges set by the user"), the nearest one ("distance: the object selected
// will be the one closer to the robot"), by closest_distance_m; ties go to
// the earlier object.
//
// Goal, in the robot frame at detection time: [x_c + d_c + x_0, y_c], with
// (x_c, y_c) the object's centroid, d_c its depth along x (max.x - min.x)
// and x_0 the user distance (standoff); "the orientation is toward the
// initial position of the robot", i.e. the goal faces the base_link origin
// of the detection. The goal is returned in odom, through the odometry pose
// of the detection.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/pose2d.h"
#include "nav/local_costmap.h"
#include "nav/target_tracker.h"
#include "perception/object_detector.h"

namespace nav {

struct ViewpointConfig {
  Eigen::Vector3d min_size_m{0.05, 0.05, 0.10};  // smallest target bounding box, x y z (m)
  Eigen::Vector3d max_size_m{1.0, 1.0, 1.2};     // largest target bounding box, x y z (m)
  double max_distance_m = 5.0;                   // farther objects (closest_distance_m) are no targets (m)
  double standoff_m = 0.6;                       // x_0: the goal's distance beyond the object's depth (m)
  double replan_distance_m = 0.25;               // a new goal farther than this from the current one re-plans (m)
  double replan_yaw_rad = 0.5;                   // ... or turned by more than this (rad)
  // The task around the formula (issue 13; the paper's sec. 6 only says "the
  // search continues in other regions and directions").
  double switch_window_s = 1.0;     // after selecting, a nearer object may still take over for this long (s)
  double search_delay_s = 2.0;      // no target this long after the first frame: search (s)
  double search_step_rad = 1.0;     // each search turn (rad)
  double search_timeout_s = 40.0;   // searching longer than this: nothing found (s)
  double face_tolerance_rad = 0.25; // an object found while searching is selected once faced this well (rad), above DWA's yaw tolerance
  int max_retries = 3;              // unreachable goals re-planned before giving up (attempts)
  double retry_delay_s = 1.0;       // standing still before each re-plan: the map updates (s)
  // Turn in place toward a given goal (no target) while waiting to re-plan,
  // so the sensors observe what blocked the way (false: stand still). With
  // a target the recovery that looks is the approach to the pose in front
  // of it (ViewpointStack::look_pose), so the wait stands still; turning then
  // too cost viewpoint_two_boxes 9 -> 3/10 (docs/viewpoint.md).
  bool face_goal_while_waiting = true;
  double goal_tolerance_m = 0.25;   // a blocked viewpoint moves to the nearest free pose this near (m), move_base's default_tolerance
};

// Reads a `viewpoint:` mapping; every field optional, unknown keys and values
// out of range rejected with file:line. Keys: min_size, max_size ([x, y, z]),
// max_distance, standoff, replan_distance, replan_yaw.
ViewpointConfig load_viewpoint_config(const config::YamlNode& node);

// Whether the object's bounding box fits the size range and it is near enough.
bool viewpoint_target_fits(const perception::DetectedObject& object, const ViewpointConfig& config);

// Index of the target object in `objects`; nullopt when none fits.
std::optional<std::size_t> choose_viewpoint_target(const std::vector<perception::DetectedObject>& objects,
                                                   const ViewpointConfig& config);

// The goal behind `object` (base_link at detection) in the robot frame of the
// detection: position [x_c + d_c + x_0, y_c], facing the frame's origin.
drivers::Pose2D viewpoint_goal_in_robot_frame(const perception::DetectedObject& object,
                                              const ViewpointConfig& config);

// The same goal in odom, `odom_pose` being the robot's odometry pose when the
// cloud of the detection was taken.
drivers::Pose2D viewpoint_goal(const perception::DetectedObject& object, const drivers::Pose2D& odom_pose,
                               const ViewpointConfig& config);

// Tracked objects (issue 13). A track qualifies when it is confirmed, was
// seen by the camera (a laser-only track has no height), was once seen whole
// (not cut by the view's side: a corner of a big table is not an object) or
// stands on the floor,
// its estimate in the robot's frame fits [min_size, max_size] and it is
// within max_distance of the robot.
bool track_fits(const Track& track, const drivers::Pose2D& robot, const TrackerConfig& tracker,
                const ViewpointConfig& config);
// The qualifying track nearest to the robot (its box), over everything seen
// so far; ties go to the older track. nullopt when none qualifies.
std::optional<int> choose_target_track(const TargetTracker& tracker, const drivers::Pose2D& robot,
                                       const ViewpointConfig& config);
// Sec. 5's goal from an estimate in the axes of `frame` (the robot's pose at
// selection): [x_c + d_c + x_0, y_c], facing the frame's origin, in odom.
drivers::Pose2D viewpoint_goal_from_extent(const TrackExtent& extent, const drivers::Pose2D& frame,
                                           const ViewpointConfig& config);

// The pose nearest to `goal` (same heading, at most max_shift_m away, on
// the costmap's cells) where no layer's inflated cost reaches the inscribed
// radius and the footprint is clear: a viewpoint beside another object may
// lie in that object's band although a pose a few centimetres off does not.
// nullopt when there is none.
std::optional<drivers::Pose2D> nearest_free_goal(const LocalCostmap& costmap, const drivers::Pose2D& goal,
                                                 double max_shift_m);

// Whether a goal from a new detection should replace the current one: it
// moved more than replan_distance or turned more than replan_yaw. Small
// changes are detection noise and keep the robot on its plan.
bool viewpoint_should_replan(const drivers::Pose2D& current_goal, const drivers::Pose2D& new_goal,
                             const ViewpointConfig& config);

}  // namespace nav
