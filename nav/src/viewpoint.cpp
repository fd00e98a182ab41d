#include "nav/viewpoint.h"

#include <cmath>
#include <numbers>

#include "drivers/pose2d.h"

namespace nav {

ViewpointConfig load_viewpoint_config(const config::YamlNode& node) {
  node.allow_only({"min_size", "max_size", "max_distance", "standoff", "replan_distance", "replan_yaw", "switch_window",
                   "search_delay", "search_step", "search_timeout", "face_tolerance", "max_retries", "retry_delay", "goal_tolerance",
                   "face_goal_while_waiting"});
  ViewpointConfig c;
  if (const auto n = node.optional("min_size")) c.min_size_m = n->vector3(0.0, 10.0, "m");
  if (const auto n = node.optional("max_size")) c.max_size_m = n->vector3(0.0, 10.0, "m");
  for (int i = 0; i < 3; ++i) {
    if (c.max_size_m[i] < c.min_size_m[i]) node["max_size"].fail("sizes at least min_size");
  }
  c.max_distance_m = node.number_or("max_distance", c.max_distance_m, 0.0, 100.0, "m");
  c.standoff_m = node.number_or("standoff", c.standoff_m, 0.0, 10.0, "m");
  c.replan_distance_m = node.number_or("replan_distance", c.replan_distance_m, 0.0, 10.0, "m");
  c.replan_yaw_rad = node.number_or("replan_yaw", c.replan_yaw_rad, 0.0, 3.2, "rad");
  c.switch_window_s = node.number_or("switch_window", c.switch_window_s, 0.0, 100.0, "s");
  c.search_delay_s = node.number_or("search_delay", c.search_delay_s, 0.0, 100.0, "s");
  c.search_step_rad = node.number_or("search_step", c.search_step_rad, 0.1, 3.2, "rad");
  c.search_timeout_s = node.number_or("search_timeout", c.search_timeout_s, 0.0, 1000.0, "s");
  c.face_tolerance_rad = node.number_or("face_tolerance", c.face_tolerance_rad, 0.01, 3.2, "rad");
  if (const auto n = node.optional("max_retries")) c.max_retries = static_cast<int>(n->integer(0, 100));
  c.retry_delay_s = node.number_or("retry_delay", c.retry_delay_s, 0.0, 100.0, "s");
  c.face_goal_while_waiting = node.boolean_or("face_goal_while_waiting", c.face_goal_while_waiting);
  c.goal_tolerance_m = node.number_or("goal_tolerance", c.goal_tolerance_m, 0.0, 5.0, "m");
  return c;
}

bool viewpoint_target_fits(const perception::DetectedObject& object, const ViewpointConfig& config) {
  const Eigen::Vector3d size = object.max - object.min;
  for (int i = 0; i < 3; ++i) {
    if (size[i] < config.min_size_m[i] || size[i] > config.max_size_m[i]) return false;
  }
  return object.closest_distance_m <= config.max_distance_m;
}

std::optional<std::size_t> choose_viewpoint_target(const std::vector<perception::DetectedObject>& objects,
                                                   const ViewpointConfig& config) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (!viewpoint_target_fits(objects[i], config)) continue;
    if (!best || objects[i].closest_distance_m < objects[*best].closest_distance_m) best = i;
  }
  return best;
}

drivers::Pose2D viewpoint_goal_in_robot_frame(const perception::DetectedObject& object,
                                              const ViewpointConfig& config) {
  const double depth = object.max.x() - object.min.x();  // d_c
  drivers::Pose2D goal;
  goal.x_m = object.centroid.x() + depth + config.standoff_m;
  goal.y_m = object.centroid.y();
  goal.yaw_rad = std::atan2(-goal.y_m, -goal.x_m);  // toward the robot's position at detection
  return goal;
}

drivers::Pose2D viewpoint_goal(const perception::DetectedObject& object, const drivers::Pose2D& odom_pose,
                               const ViewpointConfig& config) {
  drivers::Pose2D goal = drivers::compose(odom_pose, viewpoint_goal_in_robot_frame(object, config));
  goal.yaw_rad = drivers::wrap_angle(goal.yaw_rad);
  return goal;
}

bool track_fits(const Track& track, const drivers::Pose2D& robot, const TrackerConfig& tracker,
                const ViewpointConfig& config) {
  // Cut by the view's side and not standing on the floor: a corner of a big
  // table's top, not an object (Figure 5's box, with the bar that leaves the
  // view, stands on the floor).
  if (!track.confirmed || !track.seen_by_camera || !(track.seen_whole || track.grounded)) return false;
  const Eigen::Vector3d size = track_extent(track, robot, tracker).size();
  for (int i = 0; i < 3; ++i) {
    if (size[i] < config.min_size_m[i] || size[i] > config.max_size_m[i]) return false;
  }
  return track_distance(track, {robot.x_m, robot.y_m}) <= config.max_distance_m;
}

std::optional<int> choose_target_track(const TargetTracker& tracker, const drivers::Pose2D& robot,
                                       const ViewpointConfig& config) {
  std::optional<int> best;
  double best_d = 0.0;
  for (const Track& t : tracker.tracks()) {
    if (!track_fits(t, robot, tracker.config(), config)) continue;
    const double d = track_distance(t, {robot.x_m, robot.y_m});
    if (!best || d < best_d) {
      best = t.id;
      best_d = d;
    }
  }
  return best;
}

drivers::Pose2D viewpoint_goal_from_extent(const TrackExtent& e, const drivers::Pose2D& frame,
                                           const ViewpointConfig& config) {
  const double depth = e.max.x() - e.min.x();  // d_c
  drivers::Pose2D local;
  local.x_m = e.centre().x() + depth + config.standoff_m;
  local.y_m = e.centre().y();
  local.yaw_rad = std::atan2(-local.y_m, -local.x_m);  // toward the frame's origin
  drivers::Pose2D goal = drivers::compose(frame, local);
  goal.yaw_rad = drivers::wrap_angle(goal.yaw_rad);
  return goal;
}

std::optional<drivers::Pose2D> nearest_free_goal(const LocalCostmap& costmap, const drivers::Pose2D& goal,
                                                 double max_shift_m) {
  const double res = costmap.resolution_m();
  const int reach = static_cast<int>(std::ceil(max_shift_m / res));
  std::optional<drivers::Pose2D> best;
  double best_d = 0.0;
  // Offsets in whole cells, nearest first; ties: the first in scan order.
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d = res * std::hypot(dx, dy);
      if (d > max_shift_m || (best && d >= best_d)) continue;
      const drivers::Pose2D p{goal.x_m + res * dx, goal.y_m + res * dy, goal.yaw_rad};
      const std::uint8_t cost = costmap.cost_at(p.x_m, p.y_m);
      if (cost >= kCostInscribed || costmap.footprint_in_collision(p)) continue;  // also outside the window
      best = p;
      best_d = d;
    }
  }
  return best;
}

bool viewpoint_should_replan(const drivers::Pose2D& current_goal, const drivers::Pose2D& new_goal,
                             const ViewpointConfig& config) {
  const double moved = std::hypot(new_goal.x_m - current_goal.x_m, new_goal.y_m - current_goal.y_m);
  const double turned = std::fabs(drivers::wrap_angle(new_goal.yaw_rad - current_goal.yaw_rad));
  return moved > config.replan_distance_m || turned > config.replan_yaw_rad;
}

}  // namespace nav
