#pragma once
// A recording of every message a side of the run sends and receives, through
// the rosbag storage library, stamped with sim time (ros::Time from ns).
#include <rosbag/bag.h>

#include <algorithm>
#include <memory>
#include <string>

#include "rosio/messages.h"
#include "rosio/ros_error.h"

namespace rosio::detail {

class BagWriter {
 public:
  explicit BagWriter(const std::string& path) {
    if (path.empty()) return;
    bag_ = std::make_unique<rosbag::Bag>();
    try {
      bag_->open(path, rosbag::bagmode::Write);
    } catch (const rosbag::BagException& e) {
      throw RosError(path + ": cannot write the bag: " + e.what());
    }
  }
  ~BagWriter() { close(); }
  template <class M>
  void write(const std::string& topic, drivers::TimeNs t, const M& msg) {
    // rosbag refuses time 0 (ros::TIME_MIN is 1 ns): the run's first
    // instant is recorded at 1 ns, the messages' own stamps stay 0.
    if (bag_) bag_->write(topic, to_ros_time(std::max<drivers::TimeNs>(t, 1)), msg);
  }
  void close() {
    if (bag_) bag_->close();
    bag_.reset();
  }

 private:
  std::unique_ptr<rosbag::Bag> bag_;
};

}  // namespace rosio::detail
