// Camera names and where they put the camera.
#include "render/camera.h"

#include <gtest/gtest.h>

#include "render_scenes.h"
#include "sim/stereo_camera.h"

namespace render {
namespace {

TEST(Camera, UnknownNameListsTheValidOnes) {
  const auto s = test::make_scene(test::kitchen(), false);
  try {
    resolve_camera("fisheye", s.w());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fisheye"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("world, chase, top, stereo_left, stereo_right"), std::string::npos) << e.what();
  }
}

TEST(Camera, RobotCamerasNeedARobot) {
  const auto s = test::make_scene(test::kitchen(), false);
  EXPECT_NO_THROW(resolve_camera("world", s.w()));
  EXPECT_NO_THROW(resolve_camera("top", s.w()));
  EXPECT_THROW(resolve_camera("chase", s.w()), std::invalid_argument);
  EXPECT_THROW(resolve_camera("stereo_left", s.w()), std::invalid_argument);
}

TEST(Camera, BoundsCoverTheKitchenWalls) {
  const auto s = test::make_scene(test::kitchen(), false);
  const Bounds b = visual_bounds(s.w());
  EXPECT_LT(b.min.x(), -2.05);
  EXPECT_GT(b.max.x(), 3.05);
  EXPECT_NEAR(b.max.z(), 2.5, 1e-6);
}

TEST(Camera, StereoCamerasSitOnTheRobotsMountLookingForward) {
  const auto s = test::make_scene(test::kitchen(), true, {0.5, -0.3, 0.4});
  const CameraSpec left = resolve_camera("stereo_left", s.w());
  const CameraSpec right = resolve_camera("stereo_right", s.w());
  const Eigen::Isometry3d base = s.w().robot_state().pose;
  EXPECT_TRUE(left.pose.translation().isApprox(base * s.w().robot_link_in_base("stereo_left").translation(), 1e-9));
  // Optical z along the base's heading, the right camera 12 cm along the left one's x.
  EXPECT_TRUE(left.pose.linear().col(2).isApprox(base.linear().col(0), 1e-9));
  const Eigen::Vector3d offset = left.pose.inverse() * right.pose.translation();
  EXPECT_NEAR(offset.x(), 0.12, 1e-9);
  EXPECT_NEAR(offset.tail<2>().norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(left.hfov_deg, sim::StereoConfig{}.hfov_deg);
  EXPECT_FALSE(left.show_robot);
}

TEST(Camera, ChaseCameraStaysInFrontOfTheWallBehindTheRobot) {
  // 1.6 m behind the robot would be 1 m beyond the west wall (x = -2.05).
  const auto s = test::make_scene(test::kitchen(), true, {-1.5, 0.0, 0.0});
  const CameraSpec chase = resolve_camera("chase", s.w());
  EXPECT_GT(chase.pose.translation().x(), -2.0);
  EXPECT_LT(chase.pose.translation().x(), -1.5);
  const auto open = test::make_scene(test::kitchen(), true, {0.5, 0.0, 0.0});
  EXPECT_NEAR(resolve_camera("chase", open.w()).pose.translation().x(), 0.5 - 1.6, 1e-5);
}

}  // namespace
}  // namespace render
