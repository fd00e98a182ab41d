#pragma once
#include <Eigen/Core>

namespace nav {

// The depth sensor's origin the costmap and planner tests integrate clouds
// from, in base_link (m).
inline const Eigen::Vector3f kSensor(0.1f, 0.0f, 0.3f);

}  // namespace nav
