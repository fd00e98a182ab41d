#include "sim/assertion_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "config/load_error.h"

namespace sim {
namespace {

constexpr drivers::TimeNs kReportPollNs = 100 * drivers::kNsPerMillisecond;  // the stack's reports change at its rates
constexpr double kStillMps = 0.02;  // a robot slower than this has stopped (m/s)

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string seconds(drivers::TimeNs t) { return "t=" + fmt(drivers::ns_to_seconds(t)) + " s"; }

double yaw_of(const Eigen::Isometry3d& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + ("'" + names[i] + "'");
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// Signed distance of p from the edge's line, positive on `positive_side`'s
// side, and whether p projects onto the segment.
struct EdgeFrame {
  Eigen::Vector2d origin, along, normal;
  double length;
  EdgeFrame(const StopsBeforeEdge& e, const Eigen::Vector2d& positive_side) {
    origin = e.from;
    along = (e.to - e.from).normalized();
    length = (e.to - e.from).norm();
    normal = {-along.y(), along.x()};
    if ((positive_side - origin).dot(normal) < 0) normal = -normal;
  }
  double distance(const Eigen::Vector2d& p) const { return (p - origin).dot(normal); }
  bool over_segment(const Eigen::Vector2d& p) const {
    const double s = (p - origin).dot(along);
    return s >= 0 && s <= length;
  }
};

}  // namespace

AssertionMonitor::AssertionMonitor(const Scenario& scenario, const World& world, const StackProbe* probe, SnapshotHooks hooks)
    : scenario_(scenario), world_(world), probe_(probe), hooks_(std::move(hooks)) {
  start_z_m_ = world.robot_state().pose.translation().z();
  for (const auto& a : scenario.assertions) {
    Tracked t{&a};
    results_.push_back({a.kind, a.line, true, "", -1, ""});
    if (const auto* e = std::get_if<StopsBeforeEdge>(&a.check)) {
      const Eigen::Vector3d p = world.robot_state().pose.translation();
      t.start = p;  // the robot's side of the edge is the near side
      const EdgeFrame f(*e, p.head<2>());
      if (std::fabs(f.distance(p.head<2>())) < 1e-3) {
        throw config::LoadError(scenario.source.string(), a.line, "stops_before_edge", "an edge the robot does not start on");
      }
    }
    tracked_.push_back(t);
  }
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    const auto& check = tracked_[i].assertion->check;
    if (std::holds_alternative<Detects>(check) && (probe_ == nullptr || !probe_->reports_objects())) {
      fail(i, "the stack reports no detected objects (use stack: viewpoint, which detects objects in the fused cloud)");
    }
    if (std::holds_alternative<ObstacleAt>(check) && (probe_ == nullptr || !probe_->reports_obstacles())) {
      fail(i, "the stack reports no obstacle map (use stack: reactive, whose virtual obstacle map is read)");
    }
  }
}

std::string AssertionMonitor::where() const {
  const Eigen::Isometry3d p = world_.robot_state().pose;
  return "robot at (" + fmt(p.translation().x()) + ", " + fmt(p.translation().y()) + ", " + fmt(p.translation().z()) +
         ") m, yaw " + fmt(yaw_of(p)) + " rad";
}

Eigen::Vector2d AssertionMonitor::odom_to_world(const Eigen::Vector3d& p) const {
  const double c = std::cos(scenario_.start.yaw_rad), s = std::sin(scenario_.start.yaw_rad);
  return {scenario_.start.x_m + c * p.x() - s * p.y(), scenario_.start.y_m + s * p.x() + c * p.y()};
}

void AssertionMonitor::pass(std::size_t i, const std::string& message) {
  if (tracked_[i].decided) return;
  tracked_[i].decided = true;
  results_[i].passed = true;
  results_[i].message = message;
  results_[i].at_ns = world_.time_ns();
}

void AssertionMonitor::fail(std::size_t i, const std::string& message) {
  if (tracked_[i].decided) return;
  tracked_[i].decided = true;
  AssertionResult& r = results_[i];
  r.passed = false;
  r.at_ns = world_.time_ns();
  r.message = message + " at " + seconds(r.at_ns) + ", " + where();
  if (hooks_.snapshot) {
    r.snapshot = hooks_.snapshot("failure_" + r.kind + "_line" + std::to_string(r.line), "top");
    if (!r.snapshot.empty()) r.message += "; snapshot " + r.snapshot;
  }
}

void AssertionMonitor::after_step(const std::vector<std::string>& contacts) {
  const drivers::TimeNs now = world_.time_ns();
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    if (tracked_[i].decided) continue;
    const auto& check = tracked_[i].assertion->check;
    // Where a body starts is where it is after the events at t = 0 (a can placed in the lane).
    if (const auto* m = std::get_if<Moved>(&check); m && !started_) tracked_[i].start = world_.body_state(m->body).pose.translation();
    if (const auto* c = std::get_if<NoContact>(&check)) {
      for (const auto& b : contacts) {
        if (contains(scenario_.floors, b)) continue;
        if (c->bodies.empty() || contains(c->bodies, b)) {
          fail(i, "the robot touched '" + b + "'");
          break;
        }
      }
    } else if (const auto* t = std::get_if<Touches>(&check)) {
      for (const auto& b : contacts) {
        if (contains(t->bodies, b)) {
          pass(i, "the robot touched '" + b + "' at " + seconds(now) + " (as expected)");
          break;
        }
      }
    } else if (const auto* f = std::get_if<NeverFalls>(&check)) {
      const double z = world_.robot_state().pose.translation().z();
      if (z < start_z_m_ - f->max_drop_m) fail(i, "the robot fell: its base is " + fmt(start_z_m_ - z) + " m below its start height");
    }
  }
  started_ = true;
}

void AssertionMonitor::poll() {
  const drivers::TimeNs now = world_.time_ns();
  const Eigen::Isometry3d pose = world_.robot_state().pose;
  const Eigen::Vector2d xy = pose.translation().head<2>();
  const bool read_reports = now >= next_report_poll_ns_;
  if (read_reports) next_report_poll_ns_ = now + kReportPollNs;
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    Tracked& t = tracked_[i];
    if (t.decided) continue;
    const auto& check = t.assertion->check;
    if (const auto* c = std::get_if<MinClearance>(&check)) {
      const double d = world_.robot_clearance(c->body);
      t.best = std::min(t.best, d);
      if (d < c->distance_m) fail(i, "the robot came " + fmt(d) + " m from '" + c->body + "' (at least " + fmt(c->distance_m) + " m asked)");
    } else if (const auto* e = std::get_if<StopsBeforeEdge>(&check)) {
      const EdgeFrame f(*e, t.start.head<2>());
      for (const auto& corner : world_.robot_footprint()) {
        if (f.over_segment(corner) && f.distance(corner) < 0) {
          fail(i, "the robot's footprint crossed the edge by " + fmt(-f.distance(corner)) + " m");
          break;
        }
      }
    } else if (const auto* r = std::get_if<NeverEnters>(&check)) {
      const Eigen::AlignedBox2d box(r->min, r->max);
      bool inside = box.contains(xy);
      for (const auto& corner : world_.robot_footprint()) inside = inside || box.contains(corner);
      if (inside) {
        fail(i, "the robot entered [" + fmt(r->min.x()) + ", " + fmt(r->max.x()) + "] x [" + fmt(r->min.y()) + ", " + fmt(r->max.y()) + "]");
      }
    } else if (const auto* u = std::get_if<PassesUnder>(&check)) {
      const Eigen::AlignedBox3d b = world_.body_bounds(u->body);
      const Eigen::AlignedBox2d top(b.min().head<2>(), b.max().head<2>());
      const double d = top.exteriorDistance(xy);
      t.best = std::min(t.best, d);
      if (top.contains(xy)) pass(i, "base_link passed under '" + u->body + "' at " + seconds(now));
    } else if (const auto* g = std::get_if<ReachesGoal>(&check)) {
      const double d = (xy - Eigen::Vector2d(g->goal.x_m, g->goal.y_m)).norm();
      const double dyaw = std::fabs(std::remainder(yaw_of(pose) - g->goal.yaw_rad, 2 * std::numbers::pi));
      if (d < t.best) {
        t.best = d;
        t.yaw_error_at_best = dyaw;
      }
      if (d <= g->tolerance_m && dyaw <= g->yaw_tolerance_rad) {
        t.met_ns = now;
        pass(i, "reached the goal at " + seconds(now) + " (" + fmt(d) + " m, " + fmt(dyaw) + " rad off)");
      } else if (now >= g->within_ns) {
        fail(i, "the goal (" + fmt(g->goal.x_m) + ", " + fmt(g->goal.y_m) + ") was not reached by the deadline (closest " +
                    fmt(t.best) + " m with the heading " + fmt(t.yaw_error_at_best) + " rad off; tolerance " +
                    fmt(g->tolerance_m) + " m, " + fmt(g->yaw_tolerance_rad) + " rad)");
      }
    } else if (const auto* d = std::get_if<Detects>(&check)) {
      if (!read_reports && now < d->by_ns) continue;
      const Eigen::Vector2d truth = world_.body_state(d->body).pose.translation().head<2>();
      for (const auto& o : probe_->detected_objects()) t.best = std::min(t.best, (odom_to_world(o) - truth).norm());
      if (t.best <= d->tolerance_m) {
        pass(i, "detected '" + d->body + "' " + fmt(t.best) + " m from its true centre by " + seconds(now));
      } else if (now >= d->by_ns) {
        fail(i, std::isinf(t.best) ? "no object was detected by the deadline"
                               : "by the deadline the closest detection was " + fmt(t.best) + " m from '" + d->body +
                                     "' (tolerance " + fmt(d->tolerance_m) + " m)");
      }
    } else if (const auto* o = std::get_if<ObstacleAt>(&check)) {
      if (!read_reports && now < o->by_ns) continue;
      for (const auto& p : probe_->obstacle_points()) t.best = std::min(t.best, ((pose * p).head<2>() - o->point).norm());
      if (t.best <= o->tolerance_m) {
        pass(i, "the obstacle map held a point " + fmt(t.best) + " m from (" + fmt(o->point.x()) + ", " + fmt(o->point.y()) + ") at " + seconds(now));
      } else if (now >= o->by_ns) {
        fail(i, "the obstacle map held no point within " + fmt(o->tolerance_m) + " m of (" + fmt(o->point.x()) + ", " +
                    fmt(o->point.y()) + ") by the deadline" + (!std::isinf(t.best) ? " (closest " + fmt(t.best) + " m)" : ""));
      }
    } else if (const auto* v = std::get_if<Visible>(&check)) {
      if (now < v->at_ns) continue;
      const int pixels = hooks_.visible_pixels ? hooks_.visible_pixels(v->camera, v->body) : -1;
      if (pixels < 0) {
        fail(i, "no renderer is attached to count pixels");
        continue;
      }
      if (hooks_.snapshot) results_[i].snapshot = hooks_.snapshot("visible_" + v->body + "_" + v->camera + "_line" + std::to_string(t.assertion->line), v->camera);
      const std::string seen = "camera '" + v->camera + "' saw " + std::to_string(pixels) + " pixels of '" + v->body + "'";
      const bool ok = v->visible ? pixels >= v->min_pixels : pixels == 0;
      if (ok) pass(i, seen + " at " + seconds(now));
      else fail(i, seen + (v->visible ? " (at least " + std::to_string(v->min_pixels) + " asked)" : " (none asked)"));
    }
  }
  bool all_goals = false;
  for (const auto& t : tracked_) {
    if (!std::holds_alternative<ReachesGoal>(t.assertion->check)) continue;
    if (t.met_ns < 0) {
      all_goals = false;
      break;
    }
    all_goals = true;
  }
  if (all_goals && goal_time_ns_ < 0) goal_time_ns_ = now;
}

void AssertionMonitor::finish() {
  poll();
  const Eigen::Isometry3d pose = world_.robot_state().pose;
  const Eigen::Vector2d xy = pose.translation().head<2>();
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    Tracked& t = tracked_[i];
    if (t.decided) continue;
    const auto& check = t.assertion->check;
    if (const auto* c = std::get_if<NoContact>(&check)) {
      pass(i, c->bodies.empty() ? "the robot touched nothing but the floor" : "the robot touched none of " + list(c->bodies));
    } else if (const auto* tc = std::get_if<Touches>(&check)) {
      fail(i, "the robot never touched any of " + list(tc->bodies));
    } else if (std::holds_alternative<NeverFalls>(check)) {
      pass(i, "the robot stayed on its floor level");
    } else if (const auto* m = std::get_if<MinClearance>(&check)) {
      pass(i, "closest approach to '" + m->body + "' " + fmt(t.best) + " m");
    } else if (const auto* e = std::get_if<StopsBeforeEdge>(&check)) {
      const EdgeFrame f(*e, t.start.head<2>());
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& corner : world_.robot_footprint()) nearest = std::min(nearest, f.distance(corner));
      const double speed = world_.robot_state().linear_velocity.head<2>().norm();
      const std::string got = "nearest footprint corner " + fmt(nearest) + " m from the edge, speed " + fmt(speed) + " m/s";
      if (speed > kStillMps) fail(i, "the robot did not stop: " + got);
      else if (nearest < e->min_m || nearest > e->max_m) fail(i, "the robot stopped outside " + fmt(e->min_m) + ".." + fmt(e->max_m) + " m: " + got);
      else pass(i, "stopped: " + got);
    } else if (const auto* u = std::get_if<PassesUnder>(&check)) {
      fail(i, "base_link never passed under '" + u->body + "' (closest " + fmt(t.best) + " m from its footprint)");
    } else if (const auto* r = std::get_if<FinalPoseIn>(&check)) {
      const Eigen::AlignedBox2d box(r->min, r->max);
      const std::string region = "[" + fmt(r->min.x()) + ", " + fmt(r->max.x()) + "] x [" + fmt(r->min.y()) + ", " + fmt(r->max.y()) + "]";
      if (box.contains(xy)) pass(i, "final pose inside " + region);
      else fail(i, "the final pose is outside " + region);
    } else if (std::holds_alternative<NeverEnters>(check)) {
      pass(i, "the robot never entered the region");
    } else if (const auto* mv = std::get_if<Moved>(&check)) {
      const double d = (world_.body_state(mv->body).pose.translation() - t.start).head<2>().norm();
      if (d >= mv->min_distance_m) pass(i, "'" + mv->body + "' moved " + fmt(d) + " m");
      else fail(i, "'" + mv->body + "' moved only " + fmt(d) + " m (at least " + fmt(mv->min_distance_m) + " m asked)");
    } else {
      fail(i, "undecided at the end of the run");
    }
  }
}

bool AssertionMonitor::passed() const {
  return std::all_of(results_.begin(), results_.end(), [](const AssertionResult& r) { return r.passed; });
}

}  // namespace sim
