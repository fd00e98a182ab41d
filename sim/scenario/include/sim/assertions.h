#pragma once
#include <Eigen/Geometry>
#include <any>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "drivers/pose2d.h"
#include "drivers/sim_time.h"

namespace sim {

// What a scenario asserts about its run (format in docs/scenarios.md). Each
// is judged from the simulator's ground truth, except `detects` and
// `obstacle_at`, which read what the robot's stack reports (StackProbe).

// The robot touches none of `bodies` (empty: no body but the floors).
struct NoContact {
  std::vector<std::string> bodies;
};
// The robot touches at least one of `bodies` (documents a known blind spot).
struct Touches {
  std::vector<std::string> bodies;
};
// The robot's collision shapes stay at least `distance_m` from the body's.
struct MinClearance {
  std::string body;
  double distance_m = 0.0;  // (m)
};
// The robot stays on its floor level: its base never drops below the start height by more than `max_drop_m`.
struct NeverFalls {
  double max_drop_m = 0.05;  // (m)
};
// When it first comes to rest near the edge (a segment on the floor) the
// robot's nearest footprint corner is `min_m`..`max_m` short of it, and its
// footprint never reaches the edge (judges/stops_before_edge.cpp).
struct StopsBeforeEdge {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // edge segment end (world, m)
  Eigen::Vector2d to = Eigen::Vector2d::Zero();    // (world, m)
  double min_m = 0.0;                              // (m)
  double max_m = 1.0;                              // (m)
};
// The robot's base_link passes inside the body's footprint (a table: under its top).
struct PassesUnder {
  std::string body;
};
// The robot's base_link comes within `tolerance_m` (and `yaw_tolerance_rad`) of the goal by `within_ns`.
struct ReachesGoal {
  drivers::Pose2D goal;              // world (m, rad)
  double tolerance_m = 0.2;          // (m)
  double yaw_tolerance_rad = 3.2;    // (rad); the default accepts any heading
  drivers::TimeNs within_ns = 0;     // (ns of sim time)
};
// The stack reports an object whose centroid is within `tolerance_m` of the
// body's true centre (in the floor plane) by `by_ns`.
struct Detects {
  std::string body;
  double tolerance_m = 0.05;  // (m)
  drivers::TimeNs by_ns = 0;  // (ns)
};
// The stack's obstacle map holds a point within `tolerance_m` of `point` by `by_ns`.
struct ObstacleAt {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // world (m)
  std::string body;                                  // instead of the point: this body's centre where it is at each poll (a moving can)
  double tolerance_m = 0.1;                          // (m)
  drivers::TimeNs after_ns = 0;                      // only polls from this time count (ns)
  drivers::TimeNs by_ns = 0;                         // (ns)
};
// The camera sees at least `min_pixels` of the body (visible), or none of
// it (not visible), judged in the object-ID pass at one of:
//   kAt      the time `at_ns`;
//   kRest    the robot's first rest after it moved (RestWatch), so the
//            verdict follows the robot, not the clock (issue 16);
//   kWithin  some sample in [from_ns, until_ns] (every `every_ns`);
//   kDuring  every sample in [from_ns, until_ns].
struct Visible {
  enum class When { kAt, kRest, kWithin, kDuring };
  std::string body;
  std::string camera;
  int min_pixels = 1;
  bool visible = true;
  When when = When::kAt;
  drivers::TimeNs at_ns = 0;     // kAt (ns)
  drivers::TimeNs from_ns = 0;   // kWithin, kDuring (ns)
  drivers::TimeNs until_ns = 0;  // kWithin, kDuring (ns)
  drivers::TimeNs every_ns = 250 * drivers::kNsPerMillisecond;  // kWithin, kDuring: sample period (ns)
};
// At `at_ns` the camera's picture (as a snapshot draws it, overlays and
// all) matches a stored golden PNG: at most `max_fraction` of the pixels
// have a channel off by more than `tolerance` (render/golden.h). What a
// report shows, held still; goldens are rewritten only on request
// (NODSIM_UPDATE_GOLDENS=1).
struct MatchesGolden {
  std::string camera;
  std::string golden;          // PNG file, absolute (given relative to the scenario)
  int tolerance = 8;           // per channel, 0..255
  double max_fraction = 0.002; // of the pixels that may differ
  drivers::TimeNs at_ns = 0;   // (ns)
};
// At the end, base_link is inside the box (world, m).
struct FinalPoseIn {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
};
// The body ends at least `min_distance_m` from where it started (a pushed can).
struct Moved {
  std::string body;
  double min_distance_m = 0.05;  // (m)
};

// A kind's parameters, as its loader returns them (one of the structs above,
// or a struct a new kind keeps in its own file in src/judges/): read with
// std::any_cast<const T&>. Type-erased so that adding a kind touches no list
// of all kinds but the table (assertion_kinds.cpp).
using AssertionCheck = std::any;

struct Assertion {
  std::string kind;  // the YAML key: no_contact, min_clearance, ...
  int line = 0;      // in the scenario file (1-based)
  AssertionCheck check;
};

// What an assertion is about, as geometry on the floor, so a picture of its
// run can show it without the YAML: regions it forbids or requires, edges
// and lines, goals with their tolerance, and the bodies it names.
struct FigureCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // world (m)
  double radius_m = 0.0;                             // tolerance (m)
  std::optional<double> yaw_rad;                     // a goal heading, when it has one (rad)
};
struct AssertionFigure {
  std::vector<std::vector<Eigen::Vector2d>> regions;    // closed polygons (world, m)
  std::vector<std::array<Eigen::Vector2d, 2>> segments;  // edges and lines (world, m)
  std::vector<FigureCircle> circles;                    // goals and points with their tolerance
  std::vector<std::string> bodies;                      // bodies named, or touched when it failed
  bool empty() const { return regions.empty() && segments.empty() && circles.empty() && bodies.empty(); }
};

// The outcome of one assertion in one run.
struct AssertionResult {
  std::string kind;
  int line = 0;
  bool passed = true;
  std::string message;            // what held, or what failed, when and where
  drivers::TimeNs at_ns = -1;     // sim time it was decided (ns); -1 at the end
  std::string snapshot;           // file of the snapshot taken when it failed (empty: none)
  AssertionFigure figure;         // what it is about (AssertionKind::figure, and what the judge adds)
};

}  // namespace sim
