#include "rosio/wire_drivers.h"

#include "rosio/messages.h"

namespace rosio {

class WireDrivers::Laser : public drivers::LaserDriver {
 public:
  Laser(drivers::LaserDriver* inner, std::function<drivers::TimeNs()> clock) : inner_(inner), clock_(std::move(clock)) {}
  bool next_scan(drivers::LaserScan* out) override {
    drivers::LaserScan scan;
    if (!inner_->next_scan(&scan)) return false;
    const sensor_msgs::JointState pitch = pitch_msg(scan, "tilt");
    *out = from_msg(to_msg(scan), "wire");
    out->pitch_rad = pitch.position[0];
    return true;
  }
  void send(const drivers::ServoCommand& command) override { inner_->send(from_msg(to_msg(command), clock_(), "wire")); }

 private:
  drivers::LaserDriver* inner_;
  std::function<drivers::TimeNs()> clock_;
};

class WireDrivers::Stereo : public drivers::StereoDriver {
 public:
  explicit Stereo(drivers::StereoDriver* inner) : inner_(inner) {}
  bool next_frame(drivers::StereoFrame* out) override {
    drivers::StereoFrame frame;
    if (!inner_->next_frame(&frame)) return false;
    *out = from_msgs(to_msgs(frame), {"wire", "wire", "wire"});
    return true;
  }

 private:
  drivers::StereoDriver* inner_;
};

// Keeps its own history of converted readings, as the stack's ROS base
// driver keeps one of the readings it received.
class WireDrivers::Base : public drivers::BaseDriver {
 public:
  Base(drivers::BaseDriver* inner, std::function<drivers::TimeNs()> clock) : inner_(inner), clock_(std::move(clock)) {}
  void send(const drivers::VelocityCommand& command) override { inner_->send(from_twist(to_twist(command), clock_(), "wire")); }
  drivers::Odometry odometry() const override {
    sync();
    return history_.empty() ? drivers::Odometry{} : history_.newest();
  }
  const drivers::OdometryHistory& odometry_history() const override {
    sync();
    return history_;
  }

 private:
  // Every reading the simulator published since the last call, converted
  // (the ROS bridge publishes each of them once).
  void sync() const {
    const drivers::OdometryHistory& h = inner_->odometry_history();
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (h[i].stamp_ns <= last_ns_) continue;
      history_.push(from_msg(to_msg(h[i])));
      last_ns_ = h[i].stamp_ns;
    }
  }
  drivers::BaseDriver* inner_;
  std::function<drivers::TimeNs()> clock_;
  mutable drivers::OdometryHistory history_;
  mutable drivers::TimeNs last_ns_ = -1;
};

WireDrivers::WireDrivers(drivers::LaserDriver* laser, drivers::StereoDriver* stereo, drivers::BaseDriver* base,
                         std::function<drivers::TimeNs()> clock) {
  if (laser) laser_ = std::make_unique<Laser>(laser, clock);
  if (stereo) stereo_ = std::make_unique<Stereo>(stereo);
  if (base) base_ = std::make_unique<Base>(base, clock);
}
WireDrivers::~WireDrivers() = default;

drivers::LaserDriver* WireDrivers::laser() { return laser_.get(); }
drivers::StereoDriver* WireDrivers::stereo() { return stereo_.get(); }
drivers::BaseDriver* WireDrivers::base() { return base_.get(); }

drivers::VelocityCommand WireDrivers::desired(const drivers::VelocityCommand& c) { return from_msg(to_msg(c), "wire"); }

drivers::Pose2D WireDrivers::goal(const drivers::Pose2D& g) { return from_msg(pose_msg(g, 0, "odom"), "wire"); }

}  // namespace rosio
