#include "nav/target_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nav {
namespace {

struct Box2 {
  Eigen::Vector2d min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Eigen::Vector2d max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

Box2 odom_box(const Track& t) {
  Box2 b;
  for (const TrackObservation& o : t.observations) {
    for (const Eigen::Vector2d& c : o.outline) b.add(c);
  }
  return b;
}

double box_distance(const Box2& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = (b.min - p).cwiseMax(p - b.max).cwiseMax(Eigen::Vector2d::Zero());
  return d.norm();
}

double box_gap(const Box2& a, const Box2& b) {
  const Eigen::Vector2d d = (a.min - b.max).cwiseMax(b.min - a.max).cwiseMax(Eigen::Vector2d::Zero());
  return d.norm();
}

// The low and high end of `v` without its `fraction` most extreme values on
// that side, at least one once there are three.
std::size_t trim_count(std::size_t n, double fraction) {
  if (n < 3) return 0;
  return std::max<std::size_t>(1, static_cast<std::size_t>(fraction * static_cast<double>(n)));
}
double trimmed_low(std::vector<double> v, double fraction) {
  std::sort(v.begin(), v.end());
  return v[trim_count(v.size(), fraction)];
}
double trimmed_high(std::vector<double> v, double fraction) {
  std::sort(v.begin(), v.end());
  return v[v.size() - 1 - trim_count(v.size(), fraction)];
}

// Whether `o` shows the depth of an object at `centre` (odom) that the
// frame's origin sees at `bearing`: its depth was measured, or it looks at
// the object from another bearing (a side).
bool shows_depth(const TrackObservation& o, const Eigen::Vector2d& centre, double bearing, const TrackerConfig& config) {
  const double b = std::atan2(centre.y() - o.seen_from.y(), centre.x() - o.seen_from.x());
  return !o.depth_is_lower_bound || std::fabs(drivers::angle_diff(b, bearing)) > config.depth_view_change_rad;
}

// The bearing of `p` (odom) from the frame's origin.
double bearing_from(const drivers::Pose2D& frame, const Eigen::Vector2d& p) { return std::atan2(p.y() - frame.y_m, p.x() - frame.x_m); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TrackObservation observe(const perception::DetectedObject& o, const drivers::Pose2D& odom, bool outline) {
  TrackObservation obs;
  const double x0 = o.min.x(), x1 = o.max.x(), y0 = o.min.y(), y1 = o.max.y();
  if (!outline || o.outline.empty()) {
    obs.outline = {drivers::apply(odom, {x0, y0}), drivers::apply(odom, {x1, y0}), drivers::apply(odom, {x1, y1}),
                   drivers::apply(odom, {x0, y1})};
  } else {
    obs.outline.reserve(o.outline.size());
    for (const Eigen::Vector2d& q : o.outline) obs.outline.push_back(drivers::apply(odom, q));
  }
  obs.size = {x1 - x0, y1 - y0};
  obs.min_z_m = o.min.z();
  obs.max_z_m = o.max.z();
  obs.seen_from = {odom.x_m, odom.y_m};
  obs.depth_is_lower_bound = o.depth_is_lower_bound;
  obs.cut_side = o.cut_side;
  obs.laser_only = o.laser_only;
  return obs;
}

// Every other observation of the older half removed (TrackerConfig::max_observations).
void thin_older_half(std::deque<TrackObservation>* observations) {
  const std::size_t half = observations->size() / 2;
  std::deque<TrackObservation> kept;
  for (std::size_t i = 0; i < observations->size(); ++i) {
    if (i >= half || i % 2 == 0) kept.push_back(std::move((*observations)[i]));
  }
  *observations = std::move(kept);
}

}  // namespace

TrackerConfig load_tracker_config(const config::YamlNode& node) {
  node.allow_only({"association_distance", "confirm_observations", "forget_unconfirmed", "max_observations",
                   "depth_view_change", "trim_fraction", "max_assumed_depth", "floor_tolerance", "still_turn_rate",
                   "thin_when_full", "merge_outlines", "min_laser_coverage", "by_majority",
                   "far_side_from_depth_views"});
  TrackerConfig c;
  c.association_distance_m = node.number_or("association_distance", c.association_distance_m, 0.0, 5.0, "m");
  if (const auto n = node.optional("confirm_observations")) c.confirm_observations = static_cast<int>(n->integer(1, 1000));
  c.forget_unconfirmed_s = node.number_or("forget_unconfirmed", c.forget_unconfirmed_s, 0.0, 1000.0, "s");
  if (const auto n = node.optional("max_observations")) c.max_observations = static_cast<int>(n->integer(1, 100000));
  c.depth_view_change_rad = node.number_or("depth_view_change", c.depth_view_change_rad, 0.0, 3.2, "rad");
  c.trim_fraction = node.number_or("trim_fraction", c.trim_fraction, 0.0, 0.45, "1");
  c.max_assumed_depth_m = node.number_or("max_assumed_depth", c.max_assumed_depth_m, 0.0, 10.0, "m");
  c.floor_tolerance_m = node.number_or("floor_tolerance", c.floor_tolerance_m, 0.0, 1.0, "m");
  c.still_turn_rate_radps = node.number_or("still_turn_rate", c.still_turn_rate_radps, 0.0, 10.0, "rad/s");
  c.thin_when_full = node.boolean_or("thin_when_full", c.thin_when_full);
  c.merge_outlines = node.boolean_or("merge_outlines", c.merge_outlines);
  c.min_laser_coverage = node.number_or("min_laser_coverage", c.min_laser_coverage, 0.0, 1.0, "1");
  c.by_majority = node.boolean_or("by_majority", c.by_majority);
  c.far_side_from_depth_views = node.boolean_or("far_side_from_depth_views", c.far_side_from_depth_views);
  return c;
}

double track_distance(const Track& track, const Eigen::Vector2d& from) { return box_distance(odom_box(track), from); }

TrackExtent track_extent(const Track& track, const drivers::Pose2D& frame, const TrackerConfig& config) {
  TrackExtent e;
  if (track.observations.empty()) return e;
  // Each observation's box in the frame's axes.
  std::vector<Box2> local;
  std::vector<double> mins, depths, widths;
  int still = 0;
  for (const TrackObservation& o : track.observations) still += o.turning ? 0 : 1;
  const bool still_only = still >= 3;
  for (const TrackObservation& o : track.observations) {
    Box2 b;
    for (const Eigen::Vector2d& c : o.outline) b.add(drivers::apply_inverse(frame, c));
    local.push_back(b);
    if (still_only && o.turning) continue;
    mins.push_back(b.min.x());
    depths.push_back(b.max.x() - b.min.x());
    widths.push_back(b.max.y() - b.min.y());
  }
  // Views from beyond the object's back do not set the estimate: the goal is
  // defined from the side the robot selected it from, and seen from behind
  // (the robot at the viewpoint, turning to face back) the same object,
  // through drifted odometry, would move the goal the robot has reached.
  const double back = median(mins) + std::max(median(depths), median(widths));
  bool any_front = false;
  for (const TrackObservation& o : track.observations) {
    if (still_only && o.turning) continue;
    any_front = any_front || drivers::apply_inverse(frame, o.seen_from).x() < back;
  }
  // With far_side_from_depth_views, the views that show the depth of the
  // object at the middle of every observation's box (before any trimming).
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();
  double middle_bearing = 0.0;
  if (config.far_side_from_depth_views) {
    Box2 all;
    for (const Box2& b : local) all.add(b.min), all.add(b.max);
    middle = drivers::apply(frame, 0.5 * (all.min + all.max));
    middle_bearing = bearing_from(frame, middle);
  }
  std::vector<double> x0, x1, x1_seen, y0, y1, z0, z1;
  for (std::size_t i = 0; i < local.size(); ++i) {
    const TrackObservation& o = track.observations[i];
    if (still_only && o.turning) continue;
    if (any_front && drivers::apply_inverse(frame, o.seen_from).x() >= back) continue;
    const Box2& b = local[i];
    x0.push_back(b.min.x());
    x1.push_back(b.max.x());
    if (config.far_side_from_depth_views && shows_depth(o, middle, middle_bearing, config)) x1_seen.push_back(b.max.x());
    y0.push_back(b.min.y());
    y1.push_back(b.max.y());
    z0.push_back(o.min_z_m);
    z1.push_back(o.max_z_m);
  }
  const double f = config.trim_fraction;
  e.min = {trimmed_low(x0, f), trimmed_low(y0, f)};
  // The far side from the views that saw it: a view of the front alone
  // bounds the depth only from below, and when most views were of the
  // front, trimming over all of them dropped the few that saw the back
  // (a small box's depth collapsed to its front face).
  const double far = !x1_seen.empty() ? trimmed_high(x1_seen, f) : trimmed_high(x1, f);
  e.max = {std::max(far, e.min.x()), std::max(trimmed_high(y1, f), e.min.y())};
  e.min_z_m = trimmed_low(z0, f);
  e.max_z_m = std::max(trimmed_high(z1, f), e.min_z_m);

  // Was a side ever in view? From the frame's origin the object lies at
  // `bearing`; a view from elsewhere that looks at it from another bearing,
  // or a detection whose depth was measured, shows its depth.
  const Eigen::Vector2d centre = drivers::apply(frame, e.centre());
  const double bearing = bearing_from(frame, centre);
  bool depth_seen = false;
  for (const TrackObservation& o : track.observations) depth_seen = depth_seen || shows_depth(o, centre, bearing, config);
  const double width = e.max.y() - e.min.y();
  const double assumed = std::min(width, config.max_assumed_depth_m);
  if (!depth_seen && e.max.x() - e.min.x() < assumed) {
    e.max.x() = e.min.x() + assumed;
    e.depth_assumed = true;
  }
  return e;
}

Eigen::Vector2d track_centre(const Track& track, const drivers::Pose2D& frame, const TrackerConfig& config) {
  return drivers::apply(frame, track_extent(track, frame, config).centre());
}

const Track* TargetTracker::find(int id) const {
  for (const Track& t : tracks_) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

void TargetTracker::update(const std::vector<perception::DetectedObject>& objects, const drivers::Pose2D& odom,
                           drivers::TimeNs stamp_ns, double turn_rate_radps) {
  const bool turning = std::fabs(turn_rate_radps) > config_.still_turn_rate_radps;
  // Each track takes at most one detection per cycle: two objects side by
  // side are two detections, and must not both grow one track.
  std::vector<bool> taken(tracks_.size(), false);
  std::vector<Box2> boxes;
  boxes.reserve(tracks_.size());
  for (const Track& t : tracks_) boxes.push_back(odom_box(t));
  for (const perception::DetectedObject& o : objects) {
    TrackObservation obs = observe(o, odom, config_.merge_outlines);
    obs.turning = turning;
    obs.grounded = o.min.z() <= config_.floor_tolerance_m &&
                   (!o.cut_side || o.laser_coverage < 0.0 || o.laser_coverage >= config_.min_laser_coverage);
    Box2 b;
    for (const Eigen::Vector2d& c : obs.outline) b.add(c);
    std::size_t best = tracks_.size();
    double best_gap = 0.0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const double gap = box_gap(boxes[i], b);
      if (!taken[i] && gap <= config_.association_distance_m && (best == tracks_.size() || gap < best_gap)) {
        best = i;
        best_gap = gap;
      }
    }
    if (best == tracks_.size()) {
      Track t;
      t.id = next_id_++;
      t.first_seen_ns = stamp_ns;
      tracks_.push_back(std::move(t));
      taken.push_back(false);
      boxes.push_back(b);
    }
    Track& t = tracks_[best];
    taken[best] = true;
    t.whole_detections += obs.cut_side ? 0 : 1;
    t.grounded_detections += obs.grounded ? 1 : 0;
    const int seen = t.detections + 1;  // this one included (counted below)
    const auto holds = [&](int n) { return config_.by_majority ? 2 * n > seen : n > 0; };
    t.seen_whole = holds(t.whole_detections);
    t.grounded = holds(t.grounded_detections);
    t.seen_by_camera = t.seen_by_camera || !obs.laser_only;
    t.observations.push_back(std::move(obs));
    if (static_cast<int>(t.observations.size()) > config_.max_observations) {
      if (config_.thin_when_full) {
        thin_older_half(&t.observations);
      } else {
        t.observations.pop_front();
      }
    }
    ++t.detections;
    if (!turning) ++t.still_detections;
    t.last_seen_ns = stamp_ns;
    t.confirmed = t.confirmed || t.detections >= config_.confirm_observations;
  }
  const drivers::TimeNs forget_ns = drivers::seconds_to_ns(config_.forget_unconfirmed_s);
  std::erase_if(tracks_, [&](const Track& t) { return !t.confirmed && stamp_ns - t.last_seen_ns > forget_ns; });
}

}  // namespace nav
