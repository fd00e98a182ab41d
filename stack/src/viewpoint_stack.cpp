#include "stack/viewpoint_stack.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "costmap_observations.h"
#include "nav/area_of_interest.h"

namespace stack {

ViewpointStackConfig load_viewpoint_stack_config(const config::YamlNode& n) {
  n.allow_only({"fusion", "detector", "costmap", "dwa", "viewpoint", "tracker", "localizer", "goal", "control_rate_hz", "latency",
                "compute", "idle_when_done"});
  ViewpointStackConfig c;
  if (const auto f = n.optional("fusion")) c.fusion = perception::load_fusion_config(*f);
  if (const auto d = n.optional("detector")) c.detector = perception::load_detector_config(*d);
  if (const auto m = n.optional("costmap")) c.costmap = nav::load_local_costmap_config(*m);
  if (const auto d = n.optional("dwa")) c.dwa = nav::load_dwa_config(*d);
  if (const auto v = n.optional("viewpoint")) c.viewpoint = nav::load_viewpoint_config(*v);
  if (const auto t = n.optional("tracker")) c.tracker = nav::load_tracker_config(*t);
  if (const auto l = n.optional("localizer")) c.localizer = nav::load_scan_localizer_config(*l);
  if (const auto g = n.optional("goal")) {
    g->allow_only({"x", "y", "yaw"});
    c.goal = drivers::Pose2D{(*g)["x"].number(-1e3, 1e3, "m"), (*g)["y"].number(-1e3, 1e3, "m"), g->number_or("yaw", 0.0, -10, 10, "rad")};
  }
  if (const auto r = n.optional("control_rate_hz")) c.control_period_ns = drivers::seconds_to_ns(1.0 / r->number(1.0, 100.0, "Hz"));
  if (const auto l = n.optional("latency")) c.latency_ns = drivers::seconds_to_ns(l->number(0.0, 10.0, "s"));
  if (const auto m = n.optional("compute")) c.compute = load_compute_model_config(*m);
  c.idle_when_done = n.boolean_or("idle_when_done", c.idle_when_done);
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
      tracker_(config.tracker),
      localizer_(config.localizer, config.laser),
      goal_(config.goal) {
  if (goal_) state_ = State::kDriving;
}

void ViewpointStack::on_frame(const drivers::StereoFrame& frame, std::vector<perception::TimedScan>& scans,
                              const drivers::Pose2D& odom_at_frame) {
  // The scans correct the odometry first; the fusion registers its clouds
  // by odometry's shifts between them, which the correction leaves alone.
  for (const perception::TimedScan& s : scans) (void)localizer_.add_scan(s.scan, s.odom);
  const drivers::Pose2D pose = localizer_.corrected(odom_at_frame);
  // The costmap and the detector work on the registered cloud at the
  // registration's voxel size: the full cloud holds k stereo frames, and
  // clustering it point by point would cost seconds per cycle.
  const perception::Cloud::Ptr cloud = fusion_.downsample(fusion_.cycle(frame, scans, odom_at_frame));
  // Per sensor, with what each observes (issue 13, item 3).
  costmap_.update(costmap_observations(*cloud, frame, scans, config_), pose, frame.stamp_ns);
  scans.clear();
  ++cycles_;
  // What the camera and the laser could see decides which sizes are lower bounds (issue 13).
  objects_ = perception::detect_objects(*cloud, config_.detector,
                                        perception::sensor_view(config_.camera, frame, config_.fusion, config_.laser));
  objects_pose_ = pose;
  tracker_.update(objects_, pose, frame.stamp_ns, base_->odometry().angular_radps);
  if (!first_frame_ns_) first_frame_ns_ = frame.stamp_ns;
  if (!config_.goal) plan_target(pose, frame.stamp_ns);
}

drivers::Odometry ViewpointStack::odometry() const {
  drivers::Odometry odom = base_->odometry();
  odom.pose = localizer_.corrected(odom.pose);
  return odom;
}

bool ViewpointStack::task_ended() const {
  return state_ == State::kReached || state_ == State::kUnreachable || state_ == State::kNothingFound;
}

bool ViewpointStack::idle() const { return task_ended() && config_.idle_when_done; }

std::string_view ViewpointStack::status() const {
  switch (state_) {
    case State::kSearching: return "searching";
    case State::kDriving: return "driving";
    case State::kReached: return "reached";
    case State::kUnreachable: return "unreachable";
    case State::kNothingFound: return "nothing_found";
  }
  return "";
}

void ViewpointStack::commit(int track_id, const drivers::Pose2D& frame, drivers::TimeNs now) {
  target_ = nav::CommittedTarget{};
  target_->track_id = track_id;
  target_->selected_at = frame;
  selected_ns_ = now;
  state_ = State::kDriving;
  searching_ = false;
  retries_ = 0;
  goal_.reset();  // set from the estimate below
}

void ViewpointStack::plan_target(const drivers::Pose2D& odom, drivers::TimeNs now) {
  if (task_ended()) return;
  // Sec. 5: the nearest object of the right size, over all that was seen.
  const std::optional<int> best = nav::choose_target_track(tracker_, odom, config_.viewpoint);
  const drivers::TimeNs window = drivers::seconds_to_ns(config_.viewpoint.switch_window_s);
  if (!target_) {
    if (!best) return;
    if (searching_) {
      // Found while turning: face it first, so that the selection frame,
      // which decides what "behind" is, looks at the object, and the object
      // is whole in the view rather than smeared across a turning one.
      const nav::Track& found = *tracker_.find(*best);
      const Eigen::Vector2d c = nav::track_centre(found, odom, tracker_.config());
      search_yaw_ = std::atan2(c.y() - odom.y_m, c.x() - odom.x_m);
      facing_candidate_ = true;
      if (found.still_detections < 3) return;
      if (std::fabs(drivers::angle_diff(search_yaw_, odom.yaw_rad)) > config_.viewpoint.face_tolerance_rad) return;
    }
    commit(*best, odom, now);
  } else if (best && *best != target_->track_id && now - selected_ns_ <= window) {
    const drivers::Pose2D frame = target_->selected_at;  // a nearer object right after selection: same frame
    commit(*best, frame, selected_ns_);
  }
  const nav::Track* track = tracker_.find(target_->track_id);
  if (track == nullptr) return;  // confirmed tracks are kept: only an unconfirmed one can vanish
  const nav::TrackExtent e = nav::track_extent(*track, target_->selected_at, tracker_.config());
  const drivers::Pose2D& frame = target_->selected_at;
  const Eigen::Vector2d lo = drivers::apply(frame, e.min), hi = drivers::apply(frame, e.max);
  const Eigen::Vector2d c = drivers::apply(frame, e.centre());
  target_->centre_odom = {c.x(), c.y(), 0.5 * (e.min_z_m + e.max_z_m)};
  target_->min_odom = {std::min(lo.x(), hi.x()), std::min(lo.y(), hi.y()), e.min_z_m};
  target_->max_odom = {std::max(lo.x(), hi.x()), std::max(lo.y(), hi.y()), e.max_z_m};
  const drivers::Pose2D goal = nav::viewpoint_goal_from_extent(e, frame, config_.viewpoint);
  if (!goal_ || nav::viewpoint_should_replan(*goal_, goal, config_.viewpoint)) {
    goal_ = goal;
    target_->goal = goal;
  }
}

drivers::VelocityCommand ViewpointStack::drive(drivers::TimeNs now) {
  drivers::VelocityCommand stop{now, "base_link", 0.0, 0.0};
  const drivers::Odometry odom = odometry();
  if (now < retry_until_ns_) return config_.viewpoint.face_goal_while_waiting && !target_ ? face_the_way(odom, now) : stop;
  if (facing_) {  // the wait is over: the plan starts afresh
    facing_ = false;
    dwa_.reset();
  }
  if (approach_) {
    // Going to look (after the first "unreachable"): in front of the target,
    // facing it, where the sensors see what blocks the way.
    const nav::DwaResult a = dwa_.compute(costmap_, odom.pose, odom.linear_mps, odom.angular_radps, *approach_, now);
    if (a.status == nav::DwaResult::Status::kDriving) {
      drivers::VelocityCommand cmd = a.command;
      cmd.stamp_ns = now;
      return cmd;
    }
    approach_.reset();  // there, or that too is blocked: the viewpoint again
    dwa_.reset();
    return stop;
  }
  const nav::DwaResult r = dwa_.compute(costmap_, odom.pose, odom.linear_mps, odom.angular_radps, *goal_, now);
  if (r.status == nav::DwaResult::Status::kReached) state_ = State::kReached;
  if (r.status == nav::DwaResult::Status::kUnreachable) {
    // A blocked path is often a map that has not caught up (a cell that
    // flickered, a side not yet seen): stand, let the map update, re-plan.
    if (retries_ < config_.viewpoint.max_retries) {
      ++retries_;
      retry_until_ns_ = now + drivers::seconds_to_ns(config_.viewpoint.retry_delay_s);
      dwa_.reset();
      // A viewpoint in another object's band: the nearest pose that is not.
      if (target_) {
        if (const auto free = nav::nearest_free_goal(costmap_, target_->goal, config_.viewpoint.goal_tolerance_m)) goal_ = *free;
        if (retries_ == 1) approach_ = look_pose(odom.pose);
      }
      return stop;
    }
    state_ = State::kUnreachable;
  }
  drivers::VelocityCommand cmd = r.command;
  cmd.stamp_ns = now;
  return cmd;
}

drivers::VelocityCommand ViewpointStack::face_the_way(const drivers::Odometry& odom, drivers::TimeNs now) {
  // While waiting to re-plan, turn in place toward the goal: what blocked the
  // way is often out of the camera's 20 degrees (DWA left the robot facing
  // elsewhere), and a cell no sensor observes keeps its mark (issue 13,
  // class 3), so standing still re-plans on the same map (move_base's rotate
  // recovery, aimed).
  drivers::VelocityCommand stop{now, "base_link", 0.0, 0.0};
  const drivers::Pose2D& to = *goal_;
  const double dx = to.x_m - odom.pose.x_m, dy = to.y_m - odom.pose.y_m;
  if (std::hypot(dx, dy) < config_.viewpoint.goal_tolerance_m) return stop;
  const drivers::Pose2D look{odom.pose.x_m, odom.pose.y_m, std::atan2(dy, dx)};
  if (!facing_) dwa_.reset();
  facing_ = true;
  const nav::DwaResult r = dwa_.compute(costmap_, odom.pose, odom.linear_mps, odom.angular_radps, look, now);
  if (r.status != nav::DwaResult::Status::kDriving) return stop;
  drivers::VelocityCommand cmd = r.command;
  cmd.stamp_ns = now;
  return cmd;
}

std::optional<drivers::Pose2D> ViewpointStack::look_pose(const drivers::Pose2D& robot) const {
  // On the line from the target to where the robot selected it, standoff in
  // front of its near face, facing it; not worth a trip when nearly there.
  const drivers::Pose2D& frame = target_->selected_at;
  const Eigen::Vector2d c = target_->centre_odom.head<2>();
  const Eigen::Vector2d back = Eigen::Vector2d(frame.x_m, frame.y_m) - c;
  if (back.norm() < 1e-6) return std::nullopt;
  const double half = 0.5 * (target_->max_odom - target_->min_odom).head<2>().norm();
  const Eigen::Vector2d p = c + back.normalized() * std::min(back.norm(), half + config_.viewpoint.standoff_m);
  if (std::hypot(p.x() - robot.x_m, p.y() - robot.y_m) < 0.5) return std::nullopt;
  return drivers::Pose2D{p.x(), p.y(), std::atan2(-back.y(), -back.x())};
}

std::optional<double> ViewpointStack::search_hint(const drivers::Pose2D& pose) {
  // Laser-only tracks: something stands there that the camera has not seen.
  const nav::Track* nearest = nullptr;
  double nearest_d = 0.0;
  for (const nav::Track& t : tracker_.tracks()) {
    if (!t.confirmed || t.seen_by_camera || std::find(examined_.begin(), examined_.end(), t.id) != examined_.end()) continue;
    const double d = nav::track_distance(t, {pose.x_m, pose.y_m});
    if (d <= config_.viewpoint.max_distance_m && (nearest == nullptr || d < nearest_d)) {
      nearest = &t;
      nearest_d = d;
    }
  }
  if (nearest == nullptr) return std::nullopt;
  examined_.push_back(nearest->id);
  const Eigen::Vector2d c = drivers::apply(pose, nav::track_extent(*nearest, pose, tracker_.config()).centre());
  return std::atan2(c.y() - pose.y_m, c.x() - pose.x_m);
}

drivers::VelocityCommand ViewpointStack::search(drivers::TimeNs now) {
  drivers::VelocityCommand stop{now, "base_link", 0.0, 0.0};
  const drivers::TimeNs delay = drivers::seconds_to_ns(config_.viewpoint.search_delay_s);
  if (!first_frame_ns_ || now - *first_frame_ns_ < delay) return stop;
  const drivers::Odometry odom = odometry();
  if (!searching_) {
    searching_ = true;
    search_started_ns_ = now;
    search_origin_ = odom.pose;
    search_yaw_ = search_hint(odom.pose).value_or(odom.pose.yaw_rad + config_.viewpoint.search_step_rad);
  }
  if (now - search_started_ns_ > drivers::seconds_to_ns(config_.viewpoint.search_timeout_s)) {
    state_ = State::kNothingFound;
    return stop;
  }
  const drivers::Pose2D look{search_origin_.x_m, search_origin_.y_m, drivers::wrap_angle(search_yaw_)};
  const nav::DwaResult r = dwa_.compute(costmap_, odom.pose, odom.linear_mps, odom.angular_radps, look, now);
  if (r.status == nav::DwaResult::Status::kReached && !facing_candidate_) {
    search_yaw_ = search_hint(odom.pose).value_or(odom.pose.yaw_rad + config_.viewpoint.search_step_rad);
  } else if (r.status == nav::DwaResult::Status::kUnreachable) {
    state_ = State::kNothingFound;  // it cannot even turn where it stands
    return stop;
  }
  drivers::VelocityCommand cmd = r.command;
  cmd.stamp_ns = now;
  return cmd;
}

drivers::TimeNs ViewpointStack::next_deadline_ns() const {
  // Before the first tick the servo command is still to be sent.
  if (!servo_sent_) return 0;
  drivers::TimeNs t = next_control_ns_;
  if (config_.compute.enabled) {
    t = std::max(t, laptop_free_ns_);  // a due step waits for the laptop
    if (job_) t = std::min(t, job_->done_ns);
    if (waiting_frame_ && !job_ && !config_.compute.distributed) t = std::min(t, laptop_free_ns_);
  }
  if (!pending_.empty()) t = std::min(t, pending_.front().first);
  return t;
}

void ViewpointStack::tick(drivers::TimeNs now) {
  if (!servo_sent_) {
    laser_->send(nav::horizontal_scanner());
    servo_sent_ = true;
  }
  if (idle()) {
    drop_sensor_data();
  } else {
    take_sensor_data(now);
  }
  if (config_.compute.enabled) run_compute(now);
  else if (now >= next_control_ns_) control_step(now);
  while (!pending_.empty() && pending_.front().first <= now) {
    base_->send(pending_.front().second);
    pending_.pop_front();
  }
}

void ViewpointStack::take_sensor_data(drivers::TimeNs now) {
  drivers::LaserScan scan;
  while (laser_->next_scan(&scan)) {
    // The pose at the scan's centre beam, as the reactive stack takes it.
    const drivers::Pose2D at_scan = drivers::pose_at(base_->odometry_history(), drivers::scan_middle_ns(scan));
    scans_.push_back({std::move(scan), at_scan});
  }
  drivers::StereoFrame frame;
  while (stereo_->next_frame(&frame)) {
    if (!config_.compute.enabled) {
      on_frame(frame, scans_, base_->odometry().pose);
    } else {
      // A queue of one: the newest frame, with the odometry at its capture
      // (the base's history is too short for a frame processed seconds later).
      waiting_odom_ = drivers::pose_at(base_->odometry_history(), frame.stamp_ns);
      waiting_frame_ = std::move(frame);
      waiting_since_ns_ = now;
    }
  }
}

void ViewpointStack::drop_sensor_data() {
  // The task has ended: no decision is left that a frame could change
  // (plan_target and drive act only while searching or driving), so the
  // sensors' data are read and dropped, and the robot stands, commanded to
  // at every control step. The maps and the cloud stay as they were when
  // the task ended, which is what the snapshots then show.
  drivers::LaserScan scan;
  while (laser_->next_scan(&scan)) {
  }
  drivers::StereoFrame frame;
  while (stereo_->next_frame(&frame)) {
  }
  scans_.clear();
  waiting_frame_.reset();
}

void ViewpointStack::control_step(drivers::TimeNs now) {
  next_control_ns_ = now + config_.control_period_ns;  // missed steps are not made up (a ROS timer)
  drivers::VelocityCommand cmd{now, "base_link", 0.0, 0.0};
  if (state_ == State::kDriving && goal_) cmd = drive(now);
  else if (state_ == State::kSearching && !config_.goal) cmd = search(now);
  drivers::TimeNs ready = now;
  if (config_.compute.enabled) ready = laptop_free_ns_ = now + control_job_ns(config_.compute);
  pending_.emplace_back(ready + config_.latency_ns, cmd);
}

// One processor per host, one job at a time, the earliest released first.
void ViewpointStack::run_compute(drivers::TimeNs now) {
  if (job_ && job_->done_ns <= now) {
    on_frame(job_->frame, job_->scans, job_->odom);
    job_.reset();
  }
  const bool distributed = config_.compute.distributed;
  if (distributed && !job_ && waiting_frame_) start_frame_job(now);
  if (laptop_free_ns_ > now) return;
  const bool control_due = now >= next_control_ns_;
  const bool frame_due = !distributed && !job_ && waiting_frame_;
  if (frame_due && (!control_due || waiting_since_ns_ < next_control_ns_)) start_frame_job(now);
  else if (control_due) control_step(now);
}

void ViewpointStack::start_frame_job(drivers::TimeNs now) {
  const auto& points = waiting_frame_->cloud.points;
  const auto valid = static_cast<std::size_t>(std::count_if(points.begin(), points.end(), [](const auto& p) { return std::isfinite(p.z); }));
  FrameJob job;
  job.frame = std::move(*waiting_frame_);
  job.scans = std::move(scans_);
  job.odom = waiting_odom_;
  scans_.clear();
  waiting_frame_.reset();
  job.done_ns = now + frame_job_ns(config_.compute, valid, fusion_.stored_clouds(), config_.fusion.sor_enabled);
  if (!config_.compute.distributed) laptop_free_ns_ = job.done_ns;
  job_ = std::move(job);
}

}  // namespace stack
