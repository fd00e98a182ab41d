#pragma once
#include <Eigen/Geometry>
#include <cmath>

namespace drivers {

// kPi's value; spelled out because the driver headers are also
// built as C++17 (rosio/: ROS 1's message headers predate C++20).
inline constexpr double kPi = 3.141592653589793238462643383279502884;

// A pose in the plane the robot drives on.
struct Pose2D {
  double x_m = 0.0;      // position along the frame's x axis (m)
  double y_m = 0.0;      // position along the frame's y axis (m)
  double yaw_rad = 0.0;  // heading, counter-clockwise from x (rad)
};

// The one planar pose algebra of the project. Every function spells its
// arithmetic in one fixed order, so a result is the same to the bit wherever
// it is computed (the state hashes depend on it). Yaw is never wrapped
// implicitly: callers that need an angle in range say which wrap they use.

// An angle in [-pi, pi) (rad), by fmod (the planners' convention).
inline double wrap_angle(double a_rad) {
  a_rad = std::fmod(a_rad + kPi, 2.0 * kPi);
  if (a_rad < 0.0) a_rad += 2.0 * kPi;
  return a_rad - kPi;
}

// a - b as the nearest equivalent angle, in [-pi, pi] (rad), by
// std::remainder (odometry, pose shifts, assertions). Differs from
// wrap_angle(a - b) only in the last bits and at +pi.
inline double angle_diff(double a_rad, double b_rad) { return std::remainder(a_rad - b_rad, 2.0 * kPi); }

// The heading of a rotation: its x axis projected on the plane (rad).
inline double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }
inline double yaw_of(const Eigen::Isometry3d& t) { return std::atan2(t.linear()(1, 0), t.linear()(0, 0)); }

// A point given in p's frame, in the frame p is expressed in.
inline Eigen::Vector2d apply(const Pose2D& p, const Eigen::Vector2d& q) {
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  return {p.x_m + c * q.x() - s * q.y(), p.y_m + s * q.x() + c * q.y()};
}

// A point given in the frame p is expressed in, in p's frame.
inline Eigen::Vector2d apply_inverse(const Pose2D& p, const Eigen::Vector2d& q) {
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  const double dx = q.x() - p.x_m, dy = q.y() - p.y_m;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// b, given in a's frame, in the frame a is expressed in (a then b).
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const Eigen::Vector2d xy = apply(a, {b.x_m, b.y_m});
  return {xy.x(), xy.y(), a.yaw_rad + b.yaw_rad};
}

// `to` expressed in the frame of `from` (both given in one frame):
// compose(inverse(from), to), computed directly.
inline Pose2D relative(const Pose2D& from, const Pose2D& to) {
  const Eigen::Vector2d xy = apply_inverse(from, {to.x_m, to.y_m});
  return {xy.x(), xy.y(), to.yaw_rad - from.yaw_rad};
}

// The pose of the parent frame in p's frame.
inline Pose2D inverse(const Pose2D& p) { return relative(p, Pose2D{}); }

// As a 3D pose: translation (x, y, z_m), rotation yaw about z.
inline Eigen::Isometry3d to_isometry(const Pose2D& p, double z_m = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x_m, p.y_m, z_m);
  t.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// The planar part of a 3D pose: its x, y and yaw_of.
inline Pose2D from_isometry(const Eigen::Isometry3d& t) { return {t.translation().x(), t.translation().y(), yaw_of(t)}; }

// A pose with the cos and sin of its yaw computed once, for applying it to
// many points (a cloud, a polygon's vertices) without a sin and cos per point.
// A class, not an aggregate, so that braces never pick it for apply().
class CachedPose2D {
 public:
  explicit CachedPose2D(const Pose2D& p) : pose_(p), c_(std::cos(p.yaw_rad)), s_(std::sin(p.yaw_rad)) {}
  const Pose2D& pose() const { return pose_; }
  // apply(pose(), q), to the bit: the same arithmetic in the same order.
  Eigen::Vector2d apply(const Eigen::Vector2d& q) const {
    return {pose_.x_m + c_ * q.x() - s_ * q.y(), pose_.y_m + s_ * q.x() + c_ * q.y()};
  }

 private:
  Pose2D pose_;
  double c_, s_;  // std::cos and std::sin of pose_.yaw_rad
};

// The unit vector along a heading: (cos, sin) of yaw.
inline Eigen::Vector2d heading(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

}  // namespace drivers
