#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "drivers/sim_time.h"
#include "sim/assertions.h"
#include "sim/scenario.h"
#include "sim/stack_probe.h"
#include "sim/world.h"

namespace sim {

// Pictures for assertions, supplied by whoever runs the scenario (the
// renderer lives outside the simulator library).
struct SnapshotHooks {
  // Writes a snapshot of the world now from `camera`; returns the file name
  // written, or "" when no renderer is attached.
  std::function<std::string(const std::string& name, const std::string& camera)> snapshot;
  // Pixels of `body` that `camera` sees now (object-ID pass); -1 when no renderer is attached.
  std::function<int(const std::string& camera, const std::string& body)> visible_pixels;
};

// Judges a scenario's assertions while it runs, from ground truth (and the
// stack's reports for detects / obstacle_at). Lifecycle: after_step() after
// every physics step, poll() on the sim clock (10 ms), finish() once at the
// end; then results(). A failure is decided at the sim time it happens and
// triggers a snapshot of that moment.
class AssertionMonitor {
 public:
  AssertionMonitor(const Scenario& scenario, const World& world, const StackProbe* probe, SnapshotHooks hooks);

  void after_step(const std::vector<std::string>& contacts);
  void poll();
  void finish();

  const std::vector<AssertionResult>& results() const { return results_; }
  bool passed() const;
  // First sim time at which every reaches_goal assertion had held (ns); -1 if not all did.
  drivers::TimeNs goal_time_ns() const { return goal_time_ns_; }

  static constexpr drivers::TimeNs kPollPeriodNs = 10 * drivers::kNsPerMillisecond;

 private:
  struct Tracked {
    const Assertion* assertion;
    bool decided = false;
    double best = std::numeric_limits<double>::infinity();  // running minimum (closest approach, clearance, ...)
    Eigen::Vector3d start = Eigen::Vector3d::Zero();  // where the robot or body started (m)
    double yaw_error_at_best = 0.0;                  // reaches_goal: heading error at the closest approach (rad)
    drivers::TimeNs met_ns = -1;
  };
  void pass(std::size_t i, const std::string& message);
  void fail(std::size_t i, const std::string& message);
  std::string where() const;
  Eigen::Vector2d odom_to_world(const Eigen::Vector3d& p) const;

  const Scenario& scenario_;
  const World& world_;
  const StackProbe* probe_;
  SnapshotHooks hooks_;
  double start_z_m_ = 0.0;
  std::vector<Tracked> tracked_;
  std::vector<AssertionResult> results_;
  drivers::TimeNs goal_time_ns_ = -1;
  drivers::TimeNs next_report_poll_ns_ = 0;
  bool started_ = false;  // after the first physics step
};

}  // namespace sim
