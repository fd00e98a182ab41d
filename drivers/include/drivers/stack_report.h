#pragma once
#include <optional>
#include <string>
#include <vector>

#include "drivers/pose2d.h"
#include "drivers/sim_time.h"

namespace drivers {

struct Point3 {
  double x_m = 0, y_m = 0, z_m = 0;  // (m)
};

// What the stack says of itself after a tick, for whoever evaluates it (the
// simulator's assertions and overlays; rviz over ROS). The stack never
// needs it; it is what a separate stack process publishes.
struct StackReport {
  TimeNs stamp_ns = 0;                 // the tick it describes (ns)
  std::string status;                  // driving, turning, ..., searching, reached, unreachable, nothing_found
  bool has_obstacles = false;          // the reactive stack's obstacle map is reported
  std::vector<Point3> obstacles;       // its points, in base_link (m)
  bool has_objects = false;            // the viewpoint stack's objects are reported
  std::vector<Point3> objects;         // detected objects' centroids, in odom (m)
  std::optional<Point3> target;        // the committed target's centre, in odom (m)
  std::optional<Pose2D> target_selected_at;  // odometry pose when it was selected (m, rad)
};

}  // namespace drivers
