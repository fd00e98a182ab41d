// stops_before_edge: the robot comes to rest on the near side of an edge
// (a segment on the floor: a drop's rim), its nearest footprint corner
// min..max away then, and its footprint never reaches the edge at any time.
//
// Judged at the first rest near the edge (RestWatch: still for 0.3 s after
// moving), not at the end of the run, so the verdict does not depend on the
// run's length (issue 12). A rest farther than max + kNearM from the
// edge (a pause on the way) is not the one judged. Driving away after the
// rest is allowed; reaching the edge, at any time, fails.
#include <array>
#include <cmath>
#include <limits>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "../planar_geometry.h"
#include "../rest_watch.h"
#include "config/load_error.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

constexpr double kNearM = 0.5;                                      // a rest this far beyond max is not at the edge (m)

// Signed distance from the edge's line, positive on the robot's start side.
class EdgeLine {
 public:
  EdgeLine(const StopsBeforeEdge& e, const Eigen::Vector2d& near_side) : origin_(e.from) {
    const Eigen::Vector2d along = (e.to - e.from).normalized();
    normal_ = {-along.y(), along.x()};
    if ((near_side - origin_).dot(normal_) < 0) normal_ = -normal_;
  }
  double distance(const Eigen::Vector2d& p) const { return (p - origin_).dot(normal_); }
  double nearest(const std::array<Eigen::Vector2d, 4>& footprint) const {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& corner : footprint) d = std::min(d, distance(corner));
    return d;
  }

 private:
  Eigen::Vector2d origin_, normal_;
};

// A time the robot stood still, as the judge saw it begin.
struct Rest {
  drivers::TimeNs since_ns = -1;  // -1: moving
  double nearest_m = 0.0;         // nearest footprint corner from the edge then (m)
};

class StopsBeforeEdgeJudge : public Judge {
 public:
  StopsBeforeEdgeJudge(const Assertion& a, const JudgeContext& context)
      : check_(std::any_cast<const StopsBeforeEdge&>(a.check)),
        world_(context.world),
        line_(check_, world_.robot_state().pose.translation().head<2>()) {
    if (std::fabs(line_.distance(world_.robot_state().pose.translation().head<2>())) < 1e-3 || reached()) {
      throw config::LoadError(context.scenario.source.string(), a.line, "stops_before_edge", "an edge the robot does not start on");
    }
  }

  void on_poll(const PollInfo& poll, Verdict& verdict) override {
    const double nearest = line_.nearest(world_.robot_footprint());
    if (reached()) {
      verdict.fail("the robot's footprint crossed the edge (a corner " + fmt(std::max(0.0, -nearest)) + " m beyond its line)");
      return;
    }
    if (nearest < closest_m_) closest_m_ = nearest, closest_ns_ = poll.now_ns;
    if (judged_) return;  // only crossing is watched after the rest
    const bool at_rest = watch_.update(poll);
    if (watch_.since_ns() < 0) rest_ = Rest{};
    if (watch_.began_now()) rest_ = {poll.now_ns, nearest};
    if (at_rest) judge_rest(verdict);
  }

  void on_finish(Verdict& verdict) override {
    if (!judged_ && rest_.since_ns >= 0) judge_rest(verdict);  // still when the run ended: the rest it would have held
    if (verdict.decided()) return;
    if (judged_) {
      verdict.pass(rest_text() + "; the footprint never reached the edge");
    } else if (!watch_.moved()) {
      verdict.fail("the robot never moved (nearest footprint corner " + fmt(line_.nearest(world_.robot_footprint())) + " m from the edge)");
    } else {
      std::string what = "the robot never came to rest near the edge: at the end it moved at " + fmt(watch_.last_speed_mps()) +
                         " m/s with its nearest footprint corner " + fmt(line_.nearest(world_.robot_footprint())) +
                         " m from the edge (closest " + fmt(closest_m_) + " m at " + text::seconds(closest_ns_) + ")";
      if (far_rest_.since_ns >= 0) what += "; it rested only farther away (first at " + text::seconds(far_rest_.since_ns) + ", " + fmt(far_rest_.nearest_m) + " m)";
      verdict.fail(what);
    }
  }

 private:
  bool reached() const { return planar::polygon_meets_segment(world_.robot_footprint(), check_.from, check_.to); }

  void judge_rest(Verdict& verdict) {
    if (rest_.nearest_m > check_.max_m + kNearM) {
      if (far_rest_.since_ns < 0) far_rest_ = rest_;
      return;  // a pause on the way: wait for the robot to move on and rest again
    }
    judged_ = true;
    if (rest_.nearest_m < check_.min_m || rest_.nearest_m > check_.max_m) {
      verdict.fail(rest_text() + ", outside " + fmt(check_.min_m) + ".." + fmt(check_.max_m) + " m");
    }
  }

  std::string rest_text() const {
    return "the robot came to rest at " + text::seconds(rest_.since_ns) + " with its nearest footprint corner " + fmt(rest_.nearest_m) +
           " m from the edge";
  }

  const StopsBeforeEdge& check_;
  const World& world_;
  EdgeLine line_;
  RestWatch watch_;
  bool judged_ = false;  // the rest near the edge was seen (and, if outside min..max, failed)
  Rest rest_;            // the current still spell (or the judged one)
  Rest far_rest_;        // the first rest that was too far away to judge
  double closest_m_ = std::numeric_limits<double>::infinity();  // nearest corner's least distance so far (m)
  drivers::TimeNs closest_ns_ = 0;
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

AssertionFigure figure_of_stops_before_edge(const AssertionCheck& check) {
  const auto& c = std::any_cast<const StopsBeforeEdge&>(check);
  AssertionFigure f;
  f.segments.push_back({c.from, c.to});
  return f;
}

}  // namespace

AssertionKind stops_before_edge_kind() { return {"stops_before_edge", load_stops_before_edge, make_stops_before_edge, figure_of_stops_before_edge}; }

}  // namespace sim
