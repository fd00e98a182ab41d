#include "ros_runtime.h"

#include <cstdlib>
#include <mutex>

namespace rosio::detail {

void init_ros(const std::string& node_name) {
  static std::once_flag once;
  std::call_once(once, [&] {
    int argc = 0;
    ros::init(argc, nullptr, node_name, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  });
  ros::master::setRetryTimeout(ros::WallDuration(2.0));
  if (!ros::master::check()) {
    const char* uri = std::getenv("ROS_MASTER_URI");
    throw RosError(std::string("no ROS master answers at ") + (uri ? uri : "ROS_MASTER_URI (unset)") +
                   ": start one (roscore, or scripts/rosmaster-local start) and set ROS_MASTER_URI");
  }
  if (!ros::isStarted()) ros::start();
}

void spin_until(ros::CallbackQueue* queue, const std::function<bool()>& done, double timeout_s, const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) throw RosError("waited " + std::to_string(timeout_s) + " s for " + what);
    queue->callAvailable(ros::WallDuration(0.002));
  }
}

std::string type_mismatches(const std::vector<std::pair<std::string, std::string>>& expected) {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return "";
  std::string out;
  for (const auto& [name, type] : expected) {
    for (const auto& t : topics) {
      if (t.name == name && t.datatype != type && t.datatype != "*") {
        out += (out.empty() ? "" : "; ") + name + " is advertised as " + t.datatype + ", expected " + type;
      }
    }
  }
  return out;
}

}  // namespace rosio::detail
