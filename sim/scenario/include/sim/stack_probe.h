#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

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
  // unreachable); the runner logs each change as an event.
  virtual std::string status() const { return ""; }
};

}  // namespace sim
