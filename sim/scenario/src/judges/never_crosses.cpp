// never_crosses: the robot's footprint never reaches a segment on the floor,
// at any angle (a descending edge approached obliquely, a doorway's line).
#include <algorithm>
#include <array>

#include "config/load_error.h"
#include "../assertion_fields.h"
#include "../judge_text.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

struct NeverCrosses {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // segment end (world, m)
  Eigen::Vector2d to = Eigen::Vector2d::Zero();    // (world, m)
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether segments pq and ab share a point (touching counts).
bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p), d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto on = [](const Eigen::Vector2d& s, const Eigen::Vector2d& e, const Eigen::Vector2d& x, double c) {
    return c == 0 && x.x() >= std::min(s.x(), e.x()) && x.x() <= std::max(s.x(), e.x()) && x.y() >= std::min(s.y(), e.y()) &&
           x.y() <= std::max(s.y(), e.y());
  };
  return on(p, q, a, d1) || on(p, q, b, d2) || on(a, b, p, d3) || on(a, b, q, d4);
}

// Whether x lies inside the convex, counter-clockwise polygon.
bool inside(const std::array<Eigen::Vector2d, 4>& poly, const Eigen::Vector2d& x) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (cross(poly[(i + 1) % poly.size()] - poly[i], x - poly[i]) < 0) return false;
  }
  return true;
}

// The footprint (a convex quadrilateral) and the segment share a point.
bool footprint_meets(const std::array<Eigen::Vector2d, 4>& fp, const NeverCrosses& s) {
  for (std::size_t i = 0; i < fp.size(); ++i) {
    if (segments_meet(fp[i], fp[(i + 1) % fp.size()], s.from, s.to)) return true;
  }
  return inside(fp, s.from);  // the segment wholly inside the footprint
}

class NeverCrossesJudge : public Judge {
 public:
  NeverCrossesJudge(const Assertion& a, const JudgeContext& context)
      : check_(std::any_cast<const NeverCrosses&>(a.check)), world_(context.world) {
    if (footprint_meets(world_.robot_footprint(), check_)) {
      throw config::LoadError(context.scenario.source.string(), a.line, "never_crosses",
                              "a segment the robot's footprint does not start on");
    }
  }

  void on_poll(const PollInfo&, Verdict& verdict) override {
    if (footprint_meets(world_.robot_footprint(), check_)) verdict.fail("the robot's footprint reached the segment " + segment());
  }
  void on_finish(Verdict& verdict) override { verdict.pass("the robot's footprint never reached the segment " + segment()); }

 private:
  std::string segment() const {
    return "(" + fmt(check_.from.x()) + ", " + fmt(check_.from.y()) + ")-(" + fmt(check_.to.x()) + ", " + fmt(check_.to.y()) + ")";
  }

  const NeverCrosses& check_;
  const World& world_;
};

AssertionCheck load_never_crosses(const AssertionInput& in) {
  in.value.allow_only({"from", "to"});
  NeverCrosses c{fields::point2(in.value["from"]), fields::point2(in.value["to"])};
  if ((c.to - c.from).norm() < 1e-3) in.value["to"].fail("a segment end at least 1 mm from 'from'");
  return c;
}

std::unique_ptr<Judge> make_never_crosses(const Assertion& a, const JudgeContext& context) { return std::make_unique<NeverCrossesJudge>(a, context); }

}  // namespace

AssertionKind never_crosses_kind() { return {"never_crosses", load_never_crosses, make_never_crosses}; }

}  // namespace sim
