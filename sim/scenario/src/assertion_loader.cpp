#include "sim/assertion_loader.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {
namespace {

constexpr double kMaxTime = 24.0 * 3600.0;  // s
constexpr double kMaxCoord = 1e4;           // m

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 40; ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string body_name(const config::YamlNode& node, const std::vector<std::string>& bodies) {
  std::string name = node.string();
  if (std::find(bodies.begin(), bodies.end(), name) == bodies.end()) {
    node.fail("the name of a body in the world (" + joined(bodies) + "), got '" + name + "'");
  }
  return name;
}

std::vector<std::string> body_list(const config::YamlNode& node, const std::vector<std::string>& bodies) {
  std::vector<std::string> out;
  if (node.is_scalar()) {
    out.push_back(body_name(node, bodies));
  } else {
    if (!node.is_sequence()) node.fail("a body name or a list of body names");
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(body_name(node.at(i), bodies));
  }
  return out;
}

Eigen::Vector2d point2(const config::YamlNode& node) {
  const auto v = node.numbers(2, -kMaxCoord, kMaxCoord, "m");
  return {v[0], v[1]};
}

drivers::TimeNs time_of(const config::YamlNode& node, drivers::TimeNs duration_ns) {
  const drivers::TimeNs t = drivers::seconds_to_ns(node.number(0.0, kMaxTime, "s"));
  if (t > duration_ns) node.fail("a time within the scenario's duration (" + std::to_string(drivers::ns_to_seconds(duration_ns)) + " s)");
  return t;
}

}  // namespace

std::vector<std::string> scene_body_names(const WorldModel& world) {
  std::vector<std::string> out;
  for (const auto& b : world.bodies) out.push_back(b.name);
  for (const auto& m : world.models) {
    // One simulated body per group of fixed-joined links, named after the
    // group's root: the root link and each child of a movable joint.
    const Articulation& a = *m.articulation;
    out.push_back(m.name + "/" + a.links.front().name);
    for (const auto& j : a.joints) {
      if (j.type != JointType::kFixed) out.push_back(m.name + "/" + a.links[static_cast<std::size_t>(j.child)].name);
    }
  }
  return out;
}

Assertion load_assertion(const config::YamlNode& node, const std::vector<std::string>& bodies, drivers::TimeNs duration_ns) {
  if (!node.is_map() || node.keys().size() != 1) {
    node.fail("one assertion: a mapping with one key (no_contact, touches, min_clearance, never_falls, stops_before_edge, "
              "passes_under, reaches_goal, detects, obstacle_at, visible, not_visible, final_pose_in, never_enters, moved)");
  }
  Assertion a;
  a.kind = node.keys().front();
  a.line = node.line();
  const config::YamlNode n = node[a.kind];
  const auto map_or_empty = [&](std::initializer_list<std::string_view> keys) {
    if (n.is_map()) n.allow_only(keys);
    else if (n.is_scalar() || n.is_sequence()) n.fail("a mapping (or {})");
  };
  if (a.kind == "no_contact") {
    map_or_empty({"with"});
    NoContact c;
    if (n.is_map() && n.has("with")) c.bodies = body_list(n["with"], bodies);
    a.check = c;
  } else if (a.kind == "touches") {
    n.allow_only({"any_of"});
    a.check = Touches{body_list(n["any_of"], bodies)};
  } else if (a.kind == "min_clearance") {
    n.allow_only({"to", "distance"});
    a.check = MinClearance{body_name(n["to"], bodies), n["distance"].number(0.0, 10.0, "m")};
  } else if (a.kind == "never_falls") {
    map_or_empty({"max_drop"});
    NeverFalls c;
    if (n.is_map()) c.max_drop_m = n.number_or("max_drop", c.max_drop_m, 0.001, 10.0, "m");
    a.check = c;
  } else if (a.kind == "stops_before_edge") {
    n.allow_only({"from", "to", "min", "max"});
    StopsBeforeEdge c;
    c.from = point2(n["from"]);
    c.to = point2(n["to"]);
    if ((c.to - c.from).norm() < 1e-3) n["to"].fail("an edge end at least 1 mm from 'from'");
    c.min_m = n["min"].number(0.0, 10.0, "m");
    c.max_m = n["max"].number(c.min_m, 10.0, "m (at least min)");
    a.check = c;
  } else if (a.kind == "passes_under") {
    n.allow_only({"body"});
    a.check = PassesUnder{body_name(n["body"], bodies)};
  } else if (a.kind == "reaches_goal") {
    n.allow_only({"x", "y", "yaw", "tolerance", "yaw_tolerance", "within"});
    ReachesGoal c;
    c.goal.x_m = n["x"].number(-kMaxCoord, kMaxCoord, "m");
    c.goal.y_m = n["y"].number(-kMaxCoord, kMaxCoord, "m");
    c.goal.yaw_rad = n.number_or("yaw", 0.0, -10.0, 10.0, "rad");
    c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
    c.yaw_tolerance_rad = n.has("yaw") ? n.number_or("yaw_tolerance", 0.5, 0.001, 4.0, "rad") : c.yaw_tolerance_rad;
    c.within_ns = n.has("within") ? time_of(n["within"], duration_ns) : duration_ns;
    a.check = c;
  } else if (a.kind == "detects") {
    n.allow_only({"body", "tolerance", "by"});
    Detects c;
    c.body = body_name(n["body"], bodies);
    c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
    c.by_ns = n.has("by") ? time_of(n["by"], duration_ns) : duration_ns;
    a.check = c;
  } else if (a.kind == "obstacle_at") {
    n.allow_only({"x", "y", "tolerance", "by"});
    ObstacleAt c;
    c.point = {n["x"].number(-kMaxCoord, kMaxCoord, "m"), n["y"].number(-kMaxCoord, kMaxCoord, "m")};
    c.tolerance_m = n.number_or("tolerance", c.tolerance_m, 0.001, 10.0, "m");
    c.by_ns = n.has("by") ? time_of(n["by"], duration_ns) : duration_ns;
    a.check = c;
  } else if (a.kind == "visible" || a.kind == "not_visible") {
    n.allow_only({"body", "camera", "min_pixels", "at"});
    Visible c;
    c.visible = a.kind == "visible";
    c.body = body_name(n["body"], bodies);
    c.camera = n["camera"].string();
    if (c.visible) c.min_pixels = static_cast<int>(n.has("min_pixels") ? n["min_pixels"].integer(1, 100'000'000) : 1);
    else if (n.has("min_pixels")) n["min_pixels"].fail("no min_pixels for not_visible (it means zero pixels)");
    c.at_ns = n.has("at") ? time_of(n["at"], duration_ns) : duration_ns;
    a.check = c;
  } else if (a.kind == "final_pose_in") {
    n.allow_only({"min", "max"});
    FinalPoseIn c{point2(n["min"]), point2(n["max"])};
    if ((c.max.array() <= c.min.array()).any()) n["max"].fail("a corner above and right of 'min'");
    a.check = c;
  } else if (a.kind == "never_enters") {
    n.allow_only({"min", "max"});
    NeverEnters c{point2(n["min"]), point2(n["max"])};
    if ((c.max.array() <= c.min.array()).any()) n["max"].fail("a corner above and right of 'min'");
    a.check = c;
  } else if (a.kind == "moved") {
    n.allow_only({"body", "min_distance"});
    a.check = Moved{body_name(n["body"], bodies), n.number_or("min_distance", 0.05, 0.0, 100.0, "m")};
  } else {
    node.fail("a known assertion (no_contact, touches, min_clearance, never_falls, stops_before_edge, passes_under, "
              "reaches_goal, detects, obstacle_at, visible, not_visible, final_pose_in, never_enters, moved), got '" + a.kind + "'");
  }
  return a;
}

}  // namespace sim
