// stops_before_edge: at the end the robot stands still on the near side of
// an edge, its nearest footprint corner min..max away, and never crossed it.
#include <cmath>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "config/load_error.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

constexpr double kStillMps = 0.02;  // a robot slower than this has stopped (m/s)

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

class StopsBeforeEdgeJudge : public Judge {
 public:
  // The robot's side of the edge at the start is the near side.
  StopsBeforeEdgeJudge(const Assertion& a, const JudgeContext& context)
      : check_(std::any_cast<const StopsBeforeEdge&>(a.check)), world_(context.world), start_(world_.robot_state().pose.translation()) {
    const EdgeFrame f(check_, start_.head<2>());
    if (std::fabs(f.distance(start_.head<2>())) < 1e-3) {
      throw config::LoadError(context.scenario.source.string(), a.line, "stops_before_edge", "an edge the robot does not start on");
    }
  }

  void on_poll(const PollInfo&, Verdict& verdict) override {
    const EdgeFrame f(check_, start_.head<2>());
    for (const auto& corner : world_.robot_footprint()) {
      if (f.over_segment(corner) && f.distance(corner) < 0) {
        verdict.fail("the robot's footprint crossed the edge by " + fmt(-f.distance(corner)) + " m");
        break;
      }
    }
  }

  void on_finish(Verdict& verdict) override {
    const EdgeFrame f(check_, start_.head<2>());
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& corner : world_.robot_footprint()) nearest = std::min(nearest, f.distance(corner));
    const double speed = world_.robot_state().linear_velocity.head<2>().norm();
    const std::string got = "nearest footprint corner " + fmt(nearest) + " m from the edge, speed " + fmt(speed) + " m/s";
    if (speed > kStillMps) verdict.fail("the robot did not stop: " + got);
    else if (nearest < check_.min_m || nearest > check_.max_m) verdict.fail("the robot stopped outside " + fmt(check_.min_m) + ".." + fmt(check_.max_m) + " m: " + got);
    else verdict.pass("stopped: " + got);
  }

 private:
  const StopsBeforeEdge& check_;
  const World& world_;
  Eigen::Vector3d start_;  // base_link before the first step (world, m)
};

AssertionCheck load_stops_before_edge(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  n.allow_only({"from", "to", "min", "max"});
  StopsBeforeEdge c;
  c.from = fields::point2(n["from"]);
  c.to = fields::point2(n["to"]);
  if ((c.to - c.from).norm() < 1e-3) n["to"].fail("an edge end at least 1 mm from 'from'");
  c.min_m = n["min"].number(0.0, 10.0, "m");
  c.max_m = n["max"].number(c.min_m, 10.0, "m (at least min)");
  return c;
}

std::unique_ptr<Judge> make_stops_before_edge(const Assertion& a, const JudgeContext& context) { return std::make_unique<StopsBeforeEdgeJudge>(a, context); }

}  // namespace

AssertionKind stops_before_edge_kind() { return {"stops_before_edge", load_stops_before_edge, make_stops_before_edge}; }

}  // namespace sim
