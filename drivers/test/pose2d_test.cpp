#include "drivers/pose2d.h"

#include <gtest/gtest.h>

#include <numbers>

namespace drivers {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_near(const Pose2D& a, const Pose2D& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x_m, b.x_m, tol);
  EXPECT_NEAR(a.y_m, b.y_m, tol);
  EXPECT_NEAR(a.yaw_rad, b.yaw_rad, tol);
}

TEST(Pose2D, ApplyRotatesThenTranslates) {
  const Eigen::Vector2d q = apply({1.0, 2.0, kPi / 2}, {1.0, 0.0});
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), 3.0, 1e-12);
}

TEST(Pose2D, ApplyInverseUndoesApply) {
  const Pose2D p{-0.7, 3.1, 2.4};
  const Eigen::Vector2d q(0.3, -1.9);
  const Eigen::Vector2d back = apply_inverse(p, apply(p, q));
  EXPECT_NEAR(back.x(), q.x(), 1e-12);
  EXPECT_NEAR(back.y(), q.y(), 1e-12);
}

TEST(Pose2D, ComposeWithInverseIsIdentity) {
  const Pose2D p{1.5, -0.25, -2.0};
  expect_near(compose(p, inverse(p)), Pose2D{});
  expect_near(compose(inverse(p), p), Pose2D{});
}

TEST(Pose2D, RelativeIsComposeOfTheInverse) {
  const Pose2D from{2.0, 1.0, 0.6}, to{-1.0, 4.0, -2.9};
  expect_near(relative(from, to), compose(inverse(from), to));
  expect_near(compose(from, relative(from, to)), to);
}

TEST(Pose2D, ComposeIsAssociative) {
  const Pose2D a{1, 2, 0.3}, b{-0.5, 0.1, 1.2}, c{0.2, -3, -2.2};
  expect_near(compose(compose(a, b), c), compose(a, compose(b, c)));
}

TEST(Pose2D, YawIsNeverWrappedImplicitly) {
  EXPECT_DOUBLE_EQ(compose({0, 0, 3.0}, {0, 0, 3.0}).yaw_rad, 6.0);
  EXPECT_DOUBLE_EQ(relative({0, 0, -3.0}, {0, 0, 3.0}).yaw_rad, 6.0);
}

TEST(Pose2D, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.5), 0.5);
  EXPECT_NEAR(wrap_angle(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * kPi - 0.5), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), -kPi);  // [-pi, pi)
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), -kPi);
}

TEST(Pose2D, AngleDiffIsTheNearestEquivalent) {
  EXPECT_NEAR(angle_diff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angle_diff(0.1, 2 * kPi - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(angle_diff(6.0, 0.0), 6.0 - 2 * kPi, 1e-12);
}

TEST(Pose2D, IsometryRoundTrip) {
  const Pose2D p{0.4, -1.2, -2.7};
  const Eigen::Isometry3d t = to_isometry(p, 0.25);
  EXPECT_DOUBLE_EQ(t.translation().z(), 0.25);
  expect_near(from_isometry(t), p);
  const Eigen::Vector3d q = t * Eigen::Vector3d(1.0, 0.5, 0.0);
  const Eigen::Vector2d q2 = apply(p, {1.0, 0.5});
  EXPECT_NEAR(q.x(), q2.x(), 1e-12);
  EXPECT_NEAR(q.y(), q2.y(), 1e-12);
  EXPECT_NEAR(yaw_of(t), yaw_of(Eigen::Matrix3d(t.linear())), 0.0);
}

TEST(Pose2D, CachedApplyIsApplyToTheBit) {
  for (const double yaw : {0.0, 0.3, -2.7, 3.1, 1e3}) {
    const Pose2D p{0.4, -1.2, yaw};
    const CachedPose2D f(p);
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(1.0, 0.5), Eigen::Vector2d(-0.23, 0.19), Eigen::Vector2d(7e-3, -4.1)}) {
      EXPECT_EQ(f.apply(q).x(), apply(p, q).x());
      EXPECT_EQ(f.apply(q).y(), apply(p, q).y());
    }
  }
}

TEST(Pose2D, HeadingIsTheRotatedXAxis) {
  const Pose2D p{0.0, 0.0, 2.2};
  const Eigen::Vector2d h = heading(p.yaw_rad), x = apply(p, {1.0, 0.0});
  EXPECT_EQ(h.x(), x.x());
  EXPECT_EQ(h.y(), x.y());
  EXPECT_DOUBLE_EQ(h.norm(), 1.0);
}

}  // namespace
}  // namespace drivers
