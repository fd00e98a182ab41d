#pragma once
#include <deque>
#include <optional>
#include <string_view>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/base_driver.h"
#include "drivers/sensor_drivers.h"
#include "nav/committed_target.h"
#include "nav/dwa_planner.h"
#include "nav/local_costmap.h"
#include "nav/scan_localizer.h"
#include "nav/target_tracker.h"
#include "nav/viewpoint.h"
#include "perception/cloud_fusion.h"
#include "perception/object_detector.h"
#include "stack/compute_model.h"

namespace stack {

// The second paper's robot: laser + stereo fused into a registered cloud
// (section 3, Algorithms 1-2), a layered local costmap (section 4, Table 1),
// the Dynamic Window planner (Algorithm 3, Table 2), and either a fixed goal
// or viewpoint planning behind the nearest object (section 5).
struct ViewpointStackConfig {
  perception::FusionConfig fusion;
  perception::CameraMount camera;
  perception::LaserMount laser;
  perception::DetectorConfig detector;
  nav::LocalCostmapConfig costmap;
  nav::DwaConfig dwa;
  nav::ViewpointConfig viewpoint;
  nav::TrackerConfig tracker;
  nav::ScanLocalizerConfig localizer;                   // odometry corrected by the laser (nav/scan_localizer.h)
  std::optional<drivers::Pose2D> goal;                  // a fixed goal (map: the corrected odometry's frame); none: viewpoint planning
  drivers::TimeNs control_period_ns = 100'000'000;      // DWA at 10 Hz (ns)
  drivers::TimeNs latency_ns = 0;                       // compute time charged to each command (ns)
  ComputeModelConfig compute;                           // the processing time on the paper's hardware (Table 3)
  // Once the task has ended (reached, unreachable, nothing found) the
  // stack's frames are dropped unprocessed: nothing is left to decide, and
  // a robot standing at its viewpoint for the rest of a run cost as much as
  // one driving (half of viewpoint_box_against_wall's 40 s). false: the
  // maps and the cloud keep updating to the end (for the snapshots).
  bool idle_when_done = true;
};
ViewpointStackConfig load_viewpoint_stack_config(const config::YamlNode& node);

// Robot code: tick() with the time, drivers only. The laser is held level:
// the second paper's robot has a planar scanner.
//
// The task (sec. 5, and what the paper leaves open; docs/viewpoint.md):
// - searching: objects are tracked in odom (nav::TargetTracker); the nearest
//   qualifying one over everything seen becomes the committed target, and
//   the robot's pose at that moment is the frame of sec. 5's formula, kept
//   for good (never re-derived from later headings). With nothing qualifying
//   search_delay after the first frame, the robot turns in place in steps
//   (toward laser-only tracks first: the laser sees 180 degrees, the camera
//   20) until something qualifies or search_timeout: nothing_found.
// - driving: DWA to the goal; the goal follows the target's estimate only
//   when it moves more than replan_distance / replan_yaw. A nearer object
//   may take over within switch_window of the selection, not later.
//   "Unreachable" stops the robot for retry_delay (or, with
//   face_goal_while_waiting, turns it toward the goal so the sensors observe
//   what blocked it) and re-plans, up to max_retries times: then
//   unreachable for good. Each re-plan aims at the
//   nearest free pose within goal_tolerance of the viewpoint; the first one
//   goes to look first, standoff in front of the target.
// - reached: stays (the task is to be there, not to pass by).
class ViewpointStack {
 public:
  enum class State { kSearching, kDriving, kReached, kUnreachable, kNothingFound };

  ViewpointStack(const ViewpointStackConfig& config, drivers::LaserDriver* laser, drivers::StereoDriver* stereo,
                 drivers::BaseDriver* base);

  void tick(drivers::TimeNs now_ns);
  // As ReactiveStack::next_deadline_ns: the next control step or delayed
  // command's release, when tick() acts without new data.
  drivers::TimeNs next_deadline_ns() const;

  State state() const { return state_; }
  std::string_view status() const;  // searching, driving, reached, unreachable, nothing_found
  // "odom" below is the corrected odometry's frame (the localizer's map:
  // it starts at the start pose, as odometry does).
  const std::optional<drivers::Pose2D>& goal() const { return goal_; }  // the fixed goal or the target's (odom)
  const std::optional<nav::CommittedTarget>& target() const { return target_; }
  const nav::TargetTracker& tracker() const { return tracker_; }
  const nav::ScanLocalizer& localizer() const { return localizer_; }
  const std::vector<perception::DetectedObject>& objects() const { return objects_; }  // in base_link at objects_pose()
  const drivers::Pose2D& objects_pose() const { return objects_pose_; }                 // the corrected odometry when they were detected
  const nav::LocalCostmap& costmap() const { return costmap_; }
  const nav::DwaPlanner& planner() const { return dwa_; }
  std::size_t cycles() const { return cycles_; }

 private:
  drivers::Odometry odometry() const;  // the base's, its pose corrected by the localizer (map)
  bool task_ended() const;  // reached, unreachable or nothing found: nothing is left to decide
  bool idle() const;        // the task has ended and idle_when_done
  void take_sensor_data(drivers::TimeNs now);
  void drop_sensor_data();
  void on_frame(const drivers::StereoFrame& frame, std::vector<perception::TimedScan>& scans, const drivers::Pose2D& odom);
  void run_compute(drivers::TimeNs now);
  void start_frame_job(drivers::TimeNs now);
  void control_step(drivers::TimeNs now);
  void plan_target(const drivers::Pose2D& odom, drivers::TimeNs now);
  void commit(int track_id, const drivers::Pose2D& frame, drivers::TimeNs now);
  drivers::VelocityCommand drive(drivers::TimeNs now);
  drivers::VelocityCommand search(drivers::TimeNs now);
  std::optional<double> search_hint(const drivers::Pose2D& pose);
  std::optional<drivers::Pose2D> look_pose(const drivers::Pose2D& robot) const;
  drivers::VelocityCommand face_the_way(const drivers::Odometry& odom, drivers::TimeNs now);

  ViewpointStackConfig config_;
  drivers::LaserDriver* laser_;
  drivers::StereoDriver* stereo_;
  drivers::BaseDriver* base_;
  perception::CloudFusion fusion_;
  nav::LocalCostmap costmap_;
  nav::DwaPlanner dwa_;
  nav::TargetTracker tracker_;
  nav::ScanLocalizer localizer_;
  std::vector<perception::TimedScan> scans_;  // since the last stereo frame
  std::vector<perception::DetectedObject> objects_;
  drivers::Pose2D objects_pose_;
  std::optional<drivers::Pose2D> goal_;
  std::optional<nav::CommittedTarget> target_;
  drivers::TimeNs selected_ns_ = 0;
  std::optional<drivers::TimeNs> first_frame_ns_;
  // Search: turning in place about search_origin_ toward search_yaw_.
  bool searching_ = false;
  drivers::TimeNs search_started_ns_ = 0;
  drivers::Pose2D search_origin_;
  double search_yaw_ = 0.0;
  bool facing_candidate_ = false;  // turning to face an object that qualified
  std::vector<int> examined_;  // laser-only tracks already turned to
  // Recovery from "unreachable".
  int retries_ = 0;
  drivers::TimeNs retry_until_ns_ = 0;
  std::optional<drivers::Pose2D> approach_;  // going to look before re-planning (odom)
  bool facing_ = false;                      // turning toward the way while waiting to re-plan
  State state_ = State::kSearching;
  bool servo_sent_ = false;
  std::size_t cycles_ = 0;
  drivers::TimeNs next_control_ns_ = 0;
  std::deque<std::pair<drivers::TimeNs, drivers::VelocityCommand>> pending_;
  // The compute model (compute_model.h): the frame being processed, the
  // newest one waiting for its host, and when the laptop is next free.
  struct FrameJob {
    drivers::StereoFrame frame;
    std::vector<perception::TimedScan> scans;
    drivers::Pose2D odom;  // at the frame's capture: where its cloud is registered, as tf at its stamp would
    drivers::TimeNs done_ns = 0;
  };
  std::optional<FrameJob> job_;
  std::optional<drivers::StereoFrame> waiting_frame_;
  drivers::Pose2D waiting_odom_;
  drivers::TimeNs waiting_since_ns_ = 0;
  drivers::TimeNs laptop_free_ns_ = 0;
};

}  // namespace stack
