#include "sim/wheel_odometry.h"

#include <cmath>
#include <numbers>

namespace sim {

WheelOdometry::WheelOdometry(const OdometryConfig& config, const World& world, RandomStream noise)
    : config_(config), noise_(noise), separation_m_(world.robot_model().drive.wheel_separation_m), last_ns_(world.time_ns()) {
  reading_.stamp_ns = world.time_ns();
}

void WheelOdometry::update(const World& world) {
  const drivers::TimeNs now = world.time_ns();
  const double dt = drivers::ns_to_seconds(now - last_ns_);
  last_ns_ = now;
  if (dt <= 0) return;
  const BodyState s = world.robot_state();
  const double v = (s.pose.linear().transpose() * s.linear_velocity).x();
  const double w = s.angular_velocity.z();
  // What each wheel really rolled, then what its encoder makes of it.
  const double left = (v - w * separation_m_ / 2) * dt, right = (v + w * separation_m_ / 2) * dt;
  const double gl = noise_.normal(), gr = noise_.normal();
  const double left_mps = left / dt, right_mps = right / dt;
  const double left_slip = config_.slip_sigma + config_.slip_per_accel * std::fabs(left_mps - last_left_mps_) / dt;
  const double right_slip = config_.slip_sigma + config_.slip_per_accel * std::fabs(right_mps - last_right_mps_) / dt;
  last_left_mps_ = left_mps, last_right_mps_ = right_mps;
  const double left_read = left * (1.0 + config_.left_scale_error) + left_slip * std::fabs(left) * gl;
  const double right_read = right * (1.0 + config_.right_scale_error) + right_slip * std::fabs(right) * gr;
  const double ds = (left_read + right_read) / 2, dtheta = (right_read - left_read) / separation_m_;
  drivers::Pose2D& p = reading_.pose;
  const double mid = p.yaw_rad + dtheta / 2;
  p.x_m += ds * std::cos(mid);
  p.y_m += ds * std::sin(mid);
  p.yaw_rad = std::remainder(p.yaw_rad + dtheta, 2 * std::numbers::pi);
  reading_.stamp_ns = now;
  reading_.linear_mps = ds / dt;
  reading_.angular_radps = dtheta / dt;
}

}  // namespace sim
