#pragma once
// roscpp's process-wide start-up and the waiting every lockstep edge does.
// The wall clock is read here only: time-outs at the edge to another
// process (a real device's driver may hang; the sim's time never depends on it).
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "rosio/ros_error.h"

namespace rosio::detail {

// ros::init once per process (roscpp allows no more), without its SIGINT
// handler; throws RosError when no master answers at ROS_MASTER_URI.
void init_ros(const std::string& node_name);

// Spins `queue` until `done()` holds; throws RosError naming `what` after
// `timeout_s` of wall time.
void spin_until(ros::CallbackQueue* queue, const std::function<bool()>& done, double timeout_s, const std::string& what);

// The topics among `expected` (name, type) that the master knows with
// another type, as "TOPIC is advertised as X, expected Y" (ROS would just
// never connect them); empty when none.
std::string type_mismatches(const std::vector<std::pair<std::string, std::string>>& expected);

template <class M>
std::pair<std::string, std::string> typed(const std::string& topic) {
  return {topic, ros::message_traits::DataType<M>::value()};
}

}  // namespace rosio::detail
