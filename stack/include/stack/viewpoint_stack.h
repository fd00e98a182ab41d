#pragma once
#include <deque>
#include <optional>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/base_driver.h"
#include "drivers/sensor_drivers.h"
#include "nav/committed_target.h"
#include "nav/dwa_planner.h"
#include "nav/local_costmap.h"
#include "nav/viewpoint.h"
#include "perception/cloud_fusion.h"
#include "perception/object_detector.h"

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
  std::optional<drivers::Pose2D> goal;                  // a fixed goal (odom); none: viewpoint planning
  drivers::TimeNs control_period_ns = 100'000'000;      // DWA at 10 Hz (ns)
  drivers::TimeNs latency_ns = 0;                       // compute time charged to each command (ns)
};
ViewpointStackConfig load_viewpoint_stack_config(const config::YamlNode& node);

// Robot code: tick() with the time, drivers only. The laser is held level:
// the second paper's robot has a planar scanner.
class ViewpointStack {
 public:
  enum class State { kSearching, kDriving, kReached, kUnreachable, kNothingFound };

  ViewpointStack(const ViewpointStackConfig& config, drivers::LaserDriver* laser, drivers::StereoDriver* stereo,
                 drivers::BaseDriver* base);

  void tick(drivers::TimeNs now_ns);

  State state() const { return state_; }
  const std::optional<drivers::Pose2D>& goal() const { return goal_; }
  // STAND-IN (scenarios branch): empty until the lead's committed target lands.
  const std::optional<nav::CommittedTarget>& target() const { return target_; }
  const std::vector<perception::DetectedObject>& objects() const { return objects_; }  // in base_link at objects_pose()
  const drivers::Pose2D& objects_pose() const { return objects_pose_; }                 // odometry when they were detected
  const nav::LocalCostmap& costmap() const { return costmap_; }
  const nav::DwaPlanner& planner() const { return dwa_; }
  std::size_t cycles() const { return cycles_; }

 private:
  void on_frame(const drivers::StereoFrame& frame);

  ViewpointStackConfig config_;
  drivers::LaserDriver* laser_;
  drivers::StereoDriver* stereo_;
  drivers::BaseDriver* base_;
  perception::CloudFusion fusion_;
  nav::LocalCostmap costmap_;
  nav::DwaPlanner dwa_;
  std::vector<perception::TimedScan> scans_;  // since the last stereo frame
  std::vector<perception::DetectedObject> objects_;
  drivers::Pose2D objects_pose_;
  std::optional<drivers::Pose2D> goal_;
  std::optional<nav::CommittedTarget> target_;  // STAND-IN: never set on this branch
  State state_ = State::kSearching;
  bool servo_sent_ = false;
  std::size_t cycles_ = 0;
  drivers::TimeNs next_control_ns_ = 0;
  std::deque<std::pair<drivers::TimeNs, drivers::VelocityCommand>> pending_;
};

}  // namespace stack
