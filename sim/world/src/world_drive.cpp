// The robot's base: it tracks the commanded (v, w) within the drive's
// limits while a wheel stands on something, and its wheel joints follow the
// motion. Odometry is the exact motion since the start.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drivers/pose2d.h"
#include "world_impl.h"

namespace sim {

// True while a drive wheel touches something below it: only then can the
// wheels push the base.
bool World::Impl::supported() const {
  const btRigidBody* rb = robot_body->rigid.get();
  const auto is_wheel = [this](int child) {
    return std::find(wheel_children.begin(), wheel_children.end(), child) != wheel_children.end();
  };
  const int n = dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const bool is0 = m->getBody0() == rb;
    if (!is0 && m->getBody1() != rb) continue;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const btManifoldPoint& pt = m->getContactPoint(p);
      if (pt.getDistance() > 0.005f || !is_wheel(is0 ? pt.m_index0 : pt.m_index1)) continue;
      // The normal points from body 1 toward body 0.
      const btScalar up = is0 ? pt.m_normalWorldOnB.z() : -pt.m_normalWorldOnB.z();
      if (up > 0.7f) return true;
    }
  }
  return false;
}

void World::Impl::drive(double dt) {
  const DriveModel& d = robot->drive;
  const auto ramp = [dt](double current, double target, double limit, double accel) {
    target = std::clamp(target, -limit, limit);
    const double max_change = accel * dt;
    return current + std::clamp(target - current, -max_change, max_change);
  };
  const bool stale = command_stale();
  linear_mps = ramp(linear_mps, stale ? 0.0 : command.linear_mps, d.max_linear_mps, d.max_linear_accel_mps2);
  angular_radps = ramp(angular_radps, stale ? 0.0 : command.angular_radps, d.max_angular_radps, d.max_angular_accel_radps2);
  if (!supported()) return;  // wheels in the air push nothing
  btRigidBody& rb = *robot_body->rigid;
  const Eigen::Matrix3d r = robot_body->body_pose().linear();
  Eigen::Vector3d heading(r(0, 0), r(1, 0), 0.0);
  if (heading.norm() < 1e-6) return;
  heading.normalize();
  const Eigen::Vector3d v = eig(rb.getLinearVelocity());
  // A differential drive turns about the axle midpoint (base_link), not
  // about the centre of mass: v_com = v_base + w x (com - base).
  const Eigen::Vector3d lever = r * robot_body->com_in_body.translation();
  const Eigen::Vector3d planar = heading * linear_mps + Eigen::Vector3d(-angular_radps * lever.y(), angular_radps * lever.x(), 0.0);
  rb.setLinearVelocity(bt(Eigen::Vector3d(planar.x(), planar.y(), v.z())));
  const Eigen::Vector3d w = eig(rb.getAngularVelocity());
  rb.setAngularVelocity(bt(Eigen::Vector3d(w.x(), w.y(), angular_radps)));
}

void World::Impl::update_wheels(double dt) {
  const BodyState s = robot_state();
  const double v = (s.pose.linear().transpose() * s.linear_velocity).x();
  const double w = s.angular_velocity.z();
  const DriveModel& d = robot->drive;
  robot_joints[static_cast<std::size_t>(robot->left_wheel)] += (v - w * d.wheel_separation_m / 2) / d.wheel_radius_m * dt;
  robot_joints[static_cast<std::size_t>(robot->right_wheel)] += (v + w * d.wheel_separation_m / 2) / d.wheel_radius_m * dt;
}

void World::set_velocity_command(const drivers::VelocityCommand& command) {
  if (!std::isfinite(command.linear_mps) || !std::isfinite(command.angular_radps)) {
    throw std::invalid_argument("velocity command must be finite");
  }
  impl_->command = command;
  impl_->command_ns = impl_->time_ns;
}

bool World::Impl::command_stale() const {
  const drivers::TimeNs timeout = robot->drive.command_timeout_ns;
  return timeout > 0 && time_ns - command_ns > timeout;
}

bool World::base_watchdog_stopped() const { return has_robot() && impl_->command_stale(); }

bool World::robot_supported() const { return has_robot() && impl_->supported(); }

drivers::Odometry World::odometry() const {
  const BodyState s = robot_state();
  const Impl& i = *impl_;
  drivers::Odometry odom;
  odom.stamp_ns = i.time_ns;
  // The odom frame is the start pose, as on a robot whose odometry is reset at boot.
  const drivers::Pose2D now = drivers::from_isometry(s.pose);
  odom.pose = drivers::relative(i.start.pose, now);
  odom.pose.yaw_rad = drivers::angle_diff(now.yaw_rad, i.start.pose.yaw_rad);
  odom.linear_mps = (s.pose.linear().transpose() * s.linear_velocity).x();
  odom.angular_radps = s.angular_velocity.z();
  return odom;
}

}  // namespace sim
