#include "stack/viewpoint_stack.h"

#include "costmap_observations.h"
#include "nav/area_of_interest.h"

namespace stack {

ViewpointStackConfig load_viewpoint_stack_config(const config::YamlNode& n) {
  n.allow_only({"fusion", "detector", "costmap", "dwa", "viewpoint", "goal", "control_rate_hz", "latency"});
  ViewpointStackConfig c;
  if (const auto f = n.optional("fusion")) c.fusion = perception::load_fusion_config(*f);
  if (const auto d = n.optional("detector")) c.detector = perception::load_detector_config(*d);
  if (const auto m = n.optional("costmap")) c.costmap = nav::load_local_costmap_config(*m);
  if (const auto d = n.optional("dwa")) c.dwa = nav::load_dwa_config(*d);
  if (const auto v = n.optional("viewpoint")) c.viewpoint = nav::load_viewpoint_config(*v);
  if (const auto g = n.optional("goal")) {
    g->allow_only({"x", "y", "yaw"});
    c.goal = drivers::Pose2D{(*g)["x"].number(-1e3, 1e3, "m"), (*g)["y"].number(-1e3, 1e3, "m"), g->number_or("yaw", 0.0, -10, 10, "rad")};
  }
  if (const auto r = n.optional("control_rate_hz")) c.control_period_ns = drivers::seconds_to_ns(1.0 / r->number(1.0, 100.0, "Hz"));
  if (const auto l = n.optional("latency")) c.latency_ns = drivers::seconds_to_ns(l->number(0.0, 10.0, "s"));
  return c;
}

ViewpointStack::ViewpointStack(const ViewpointStackConfig& config, drivers::LaserDriver* laser,
                               drivers::StereoDriver* stereo, drivers::BaseDriver* base)
    : config_(config),
      laser_(laser),
      stereo_(stereo),
      base_(base),
      fusion_(config.fusion, config.camera, config.laser),
      costmap_(config.costmap),
      dwa_(config.dwa),
      goal_(config.goal) {
  if (goal_) state_ = State::kDriving;
}

void ViewpointStack::on_frame(const drivers::StereoFrame& frame) {
  const drivers::Pose2D odom = base_->odometry().pose;
  // The costmap and the detector work on the registered cloud at the
  // registration's voxel size: the full cloud holds k stereo frames, and
  // clustering it point by point would cost seconds per cycle.
  const perception::Cloud::Ptr cloud = fusion_.downsample(fusion_.cycle(frame, scans_, odom));
  // Per sensor, with what each observes (issue 13, item 3).
  costmap_.update(costmap_observations(*cloud, frame, scans_, config_), odom, frame.stamp_ns);
  scans_.clear();
  ++cycles_;
  objects_ = perception::detect_objects(*cloud, config_.detector);
  objects_pose_ = odom;
  if (config_.goal || state_ == State::kReached || state_ == State::kUnreachable) return;
  // Section 5: the nearest object of the right size; its rear is the goal.
  const auto target = nav::choose_viewpoint_target(objects_, config_.viewpoint);
  if (!target) return;
  const drivers::Pose2D goal = nav::viewpoint_goal(objects_[*target], odom, config_.viewpoint);
  if (!goal_ || nav::viewpoint_should_replan(*goal_, goal, config_.viewpoint)) {
    goal_ = goal;
    state_ = State::kDriving;
  }
}

void ViewpointStack::tick(drivers::TimeNs now) {
  if (!servo_sent_) {
    laser_->send(nav::horizontal_scanner());
    servo_sent_ = true;
  }
  drivers::LaserScan scan;
  while (laser_->next_scan(&scan)) {
    // The pose at the scan's centre beam, as the reactive stack takes it.
    const drivers::Pose2D at_scan = drivers::pose_at(base_->odometry_history(), drivers::scan_middle_ns(scan));
    scans_.push_back({std::move(scan), at_scan});
  }
  drivers::StereoFrame frame;
  while (stereo_->next_frame(&frame)) on_frame(frame);
  if (now >= next_control_ns_) {
    next_control_ns_ = now + config_.control_period_ns;
    drivers::VelocityCommand cmd{now, "base_link", 0.0, 0.0};
    if (state_ == State::kDriving && goal_) {
      const drivers::Odometry odom = base_->odometry();
      const nav::DwaResult r = dwa_.compute(costmap_, odom.pose, odom.linear_mps, odom.angular_radps, *goal_, now);
      cmd = r.command;
      cmd.stamp_ns = now;
      if (r.status == nav::DwaResult::Status::kReached) state_ = State::kReached;
      if (r.status == nav::DwaResult::Status::kUnreachable) state_ = State::kUnreachable;
    }
    pending_.emplace_back(now + config_.latency_ns, cmd);
  }
  while (!pending_.empty() && pending_.front().first <= now) {
    base_->send(pending_.front().second);
    pending_.pop_front();
  }
}

}  // namespace stack
