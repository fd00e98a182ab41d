#pragma once
// The stack-side drivers, fed message by message (from topics or a bag):
// scans paired with the tilt joint's pitch, stereo frames assembled from
// their three messages, the base's odometry history. Outputs go to a sink.
#include <deque>
#include <functional>
#include <map>

#include "drivers/base_driver.h"
#include "drivers/sensor_drivers.h"

#include "rosio/messages.h"
#include "rosio/ros_config.h"

namespace rosio::detail {

struct OutputSink {
  std::function<void(const drivers::VelocityCommand&)> velocity;
  std::function<void(const drivers::ServoCommand&)> servo;
};

class StackInputs : public drivers::LaserDriver, public drivers::StereoDriver, public drivers::BaseDriver {
 public:
  StackInputs(const RosConfig& config, OutputSink sink) : config_(config), sink_(std::move(sink)) {}

  void on_scan(const sensor_msgs::LaserScan& m);
  void on_joints(const sensor_msgs::JointState& m);
  void on_disparity(const stereo_msgs::DisparityImage& m);
  void on_info(const sensor_msgs::CameraInfo& m);
  void on_cloud(const sensor_msgs::PointCloud2& m);
  void on_odometry(const nav_msgs::Odometry& m);

  bool next_scan(drivers::LaserScan* out) override;
  void send(const drivers::ServoCommand& command) override { sink_.servo(command); }
  bool next_frame(drivers::StereoFrame* out) override;
  void send(const drivers::VelocityCommand& command) override { sink_.velocity(command); }
  drivers::Odometry odometry() const override { return history_.empty() ? drivers::Odometry{} : history_.newest(); }
  const drivers::OdometryHistory& odometry_history() const override { return history_; }

 private:
  void pair_scans();
  void assemble(drivers::TimeNs stamp);

  RosConfig config_;
  OutputSink sink_;
  std::deque<drivers::LaserScan> unpaired_;            // waiting for a pitch at their centre beam
  std::deque<std::pair<drivers::TimeNs, double>> pitches_;  // the tilt joint's (stamp, position), last second
  std::deque<drivers::LaserScan> scans_;
  std::map<drivers::TimeNs, StereoMessages> parts_;    // by stamp, until all three are in
  std::map<drivers::TimeNs, int> have_;                // bit 0 disparity, 1 info, 2 cloud
  std::deque<drivers::StereoFrame> frames_;
  drivers::OdometryHistory history_;
};

}  // namespace rosio::detail
