#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "drivers/pose2d.h"

namespace sim {

// What the robot's software reports, for assertions on perception. The
// adapter over a real stack lives at the edge (apps), so the simulator
// never sees the stack's types; a stack that lacks a report says so.
class StackProbe {
 public:
  virtual ~StackProbe() = default;
  virtual bool reports_objects() const { return false; }
  // Centroids of the objects the stack detected, in its odometry frame (m).
  virtual std::vector<Eigen::Vector3d> detected_objects() const { return {}; }
  virtual bool reports_obstacles() const { return false; }
  // Points of the stack's obstacle map, in base_link (m).
  virtual std::vector<Eigen::Vector3d> obstacle_points() const { return {}; }
  virtual bool reports_status() const { return false; }
  // A word on what the stack is doing (searching, driving, reached,
  // unreachable, nothing_found, blocked, ...); the runner logs each change as an event.
  virtual std::string status() const { return ""; }
  // Every word status() can return (empty: not said), so that stack_status
  // refuses a word the stack never reports (a typo) at once.
  virtual std::vector<std::string> status_words() const { return {}; }
  // The object the stack committed to (paper 2, sec. 5: "the object
  // selected"), for `targets` and `ends_at_viewpoint: {from: selection}`.
  virtual bool reports_target() const { return false; }
  // Its centre, in the stack's odometry frame (which starts at the start pose) (m); none: no target now.
  virtual std::optional<Eigen::Vector3d> committed_target() const { return std::nullopt; }
  // The robot's odometry pose when it selected that object (m, rad); none: no target now.
  virtual std::optional<drivers::Pose2D> target_selected_at() const { return std::nullopt; }
};

}  // namespace sim
