// never_enters: the robot's footprint never enters a region on the floor: an
// axis-aligned box, an oriented box or a simple polygon (world, m). Neither a
// footprint corner nor a footprint edge may reach it, so a region thinner
// than the gap between two corners (a table leg, a stair's corner) is caught.
#include <cmath>
#include <numbers>

#include "../assertion_fields.h"
#include "../judge_text.h"
#include "../planar_geometry.h"
#include "sim/assertion_kinds.h"

namespace sim {
namespace {

using text::fmt;

struct NeverEnters {
  planar::Polygon region;  // world (m)
  std::string name;        // how messages name it: "[x0, x1] x [y0, y1]", "the box at (x, y)", "the polygon (x, y), ..."
};

class NeverEntersJudge : public Judge {
 public:
  NeverEntersJudge(const NeverEnters& check, const JudgeContext& context) : check_(check), world_(context.world) {}

  void on_poll(const PollInfo&, Verdict& verdict) override {
    const auto footprint = world_.robot_footprint();
    if (planar::polygons_meet(footprint, check_.region)) verdict.fail("the robot entered " + check_.name);
  }
  void on_finish(Verdict& verdict) override { verdict.pass("the robot never entered " + check_.name); }

 private:
  const NeverEnters& check_;
  const World& world_;
};

std::string region_point(const Eigen::Vector2d& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }

// {center: [x, y], size: [length, width], yaw_deg: a}
NeverEnters load_oriented_region(const config::YamlNode& n) {
  n.allow_only({"center", "size", "yaw_deg"});
  const Eigen::Vector2d center = fields::point2(n["center"]);
  const auto size = n["size"].numbers(2, 1e-3, 2 * fields::kMaxCoord, "m");
  const double yaw_deg = n.number_or("yaw_deg", 0.0, -360.0, 360.0, "deg");
  NeverEnters c;
  c.region = planar::oriented_box(center, {size[0], size[1]}, yaw_deg * std::numbers::pi / 180.0);
  c.name = "the " + fmt(size[0]) + " x " + fmt(size[1]) + " m box at " + region_point(center) + ", yaw " + fmt(yaw_deg, 1) + " deg";
  return c;
}

// {polygon: [[x, y], [x, y], [x, y], ...]}: simple, with an area.
NeverEnters load_polygon_region(const config::YamlNode& n) {
  n.allow_only({"polygon"});
  const config::YamlNode list = n["polygon"];
  if (!list.is_sequence() || list.size() > 1000) list.fail("a list of 3 to 1000 points [x, y]");
  NeverEnters c;
  for (std::size_t i = 0; i < list.size(); ++i) c.region.push_back(fields::point2(list.at(i)));
  if (const std::string problem = planar::simplicity_problem(c.region); !problem.empty()) list.fail(problem);
  c.name = "the polygon " + region_point(c.region[0]);
  for (std::size_t i = 1; i < c.region.size() && i < 6; ++i) c.name += "-" + region_point(c.region[i]);
  if (c.region.size() > 6) c.name += "-...";
  return c;
}

AssertionCheck load_never_enters(const AssertionInput& in) {
  const config::YamlNode& n = in.value;
  if (!n.is_map()) n.fail("a region: {min, max}, {center, size, yaw_deg} or {polygon}");
  if (n.has("polygon")) return load_polygon_region(n);
  if (n.has("center")) return load_oriented_region(n);
  if (!n.has("min")) n.fail("a region: {min: [x, y], max: [x, y]}, {center: [x, y], size: [l, w], yaw_deg: a} or {polygon: [[x, y], ...]}");
  Eigen::Vector2d min, max;
  fields::box2(n, &min, &max);
  NeverEnters c;
  c.region = {min, {max.x(), min.y()}, max, {min.x(), max.y()}};
  c.name = "[" + fmt(min.x()) + ", " + fmt(max.x()) + "] x [" + fmt(min.y()) + ", " + fmt(max.y()) + "]";
  return c;
}

AssertionFigure figure_of_never_enters(const AssertionCheck& check) {
  const auto& c = std::any_cast<const NeverEnters&>(check);
  AssertionFigure f;
  f.regions.push_back(c.region);
  return f;
}

}  // namespace

AssertionKind never_enters_kind() { return {"never_enters", load_never_enters, make_judge_from<NeverEntersJudge, NeverEnters>, figure_of_never_enters}; }

}  // namespace sim
