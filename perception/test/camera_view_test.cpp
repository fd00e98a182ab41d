// The stereo pair's view volume (camera_view.h): the heights it sees at a
// distance, its side edges, and agreement with projecting into the images.
#include "perception/camera_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "test_noise.h"

namespace perception {
namespace {

constexpr double kViewTanV = 0.75 * 0.17632698070846498;  // tan(10 deg) * 240 / 320
constexpr double kViewCameraZ = 0.522;

TEST(CameraView, TheLevelPioneerPairSeesNoFloorNearerThanAbout3_9m) {
  const CameraView view;  // the Pioneer's mount, near 0.4 m, far 5 m
  // 1.5 m ahead of base_link is 1.51 m ahead of the camera.
  const auto at = view.visible_heights(1.5, 0.0);
  ASSERT_TRUE(at);
  EXPECT_NEAR(at->min_z_m, kViewCameraZ - kViewTanV * 1.51, 1e-5);
  EXPECT_NEAR(at->max_z_m, kViewCameraZ + kViewTanV * 1.51, 1e-5);
  EXPECT_NEAR(*view.lowest_visible_z(1.5, 0.0), 0.322, 0.001);  // the 0.52 - 0.13 d
  // The floor comes into view at 0.522 / 0.132 - 0.01 = 3.94 m.
  EXPECT_GT(*view.lowest_visible_z(3.9, 0.0), 0.0);
  EXPECT_LT(*view.lowest_visible_z(4.0, 0.0), 0.0);
  // Nothing nearer than the near cut (0.4 m depth) or beyond the far one (5 m).
  EXPECT_FALSE(view.visible_heights(0.35, 0.0));
  EXPECT_FALSE(view.visible_heights(5.1, 0.0));
  EXPECT_TRUE(view.in_view({1.5, 0.0, 0.5}));
  EXPECT_FALSE(view.in_view({1.5, 0.0, 0.3}));  // below the lower edge there
  EXPECT_FALSE(view.in_view({1.5, 0.0, 0.75}));  // above the upper one
}

TEST(CameraView, BothCamerasMustSeeAPointSoTheSideEdgesAreSymmetricBetweenThem) {
  const CameraView view;
  // Left camera at y = 0.06, right at -0.06, +-10 deg each: both see
  // |y| <= 0.1763 (x + 0.01) - 0.06.
  const double half_width = std::tan(10.0 * std::numbers::pi / 180.0) * 1.51 - 0.06;
  EXPECT_TRUE(view.visible_heights(1.5, half_width - 0.001));
  EXPECT_TRUE(view.visible_heights(1.5, -half_width + 0.001));
  EXPECT_FALSE(view.visible_heights(1.5, half_width + 0.001));
  EXPECT_FALSE(view.visible_heights(1.5, -half_width - 0.001));
  // The side margin is the distance to the edge plane: cos(10 deg) times the lateral gap.
  EXPECT_NEAR(view.side_margin_m({1.5, 0.0, 0.5}), half_width * std::cos(10.0 * std::numbers::pi / 180.0), 1e-6);
  EXPECT_LT(view.side_margin_m({1.5, half_width + 0.1, 0.5}), 0.0);
  // One camera: the left frustum alone, not centred.
  CameraMount mono;
  mono.baseline_m = 0.0;
  const CameraView left = CameraView::from_mount(mono, 0.4, 5.0);
  EXPECT_TRUE(left.visible_heights(1.5, half_width + 0.1));
  EXPECT_FALSE(left.visible_heights(1.5, -half_width - 0.01));
}

// Projects into a pinhole image: the reference in_view must agree with.
bool view_projects_inside(const Eigen::Isometry3d& optical_in_base, double fx, double cx, double cy, int w, int h,
                          const Eigen::Vector3d& p, double near, double far) {
  const Eigen::Vector3d q = optical_in_base.inverse() * p;
  if (q.z() < near || q.z() > far) return false;
  const double u = fx * q.x() / q.z() + cx, v = fx * q.y() / q.z() + cy;
  return u >= 0 && u <= w - 1 && v >= 0 && v <= h - 1;
}

TEST(CameraView, ATiltedCameraAgreesWithProjectingIntoItsImageAndHeightsBoundTheView) {
  // The pair pitched down 15 deg: the floor is seen near the robot.
  CameraMount mount;
  mount.optical_in_base = mount.optical_in_base *
                          Eigen::AngleAxisd(-15.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX());  // optical x: pitch
  mount.baseline_m = 0.0;
  drivers::StereoFrame frame;
  frame.width = 320, frame.height = 240;
  frame.fx = frame.fy = 160.0 / std::tan(10.0 * std::numbers::pi / 180.0);
  frame.cx = 159.5, frame.cy = 119.5;
  const CameraView view = CameraView::from_frame(mount, frame, 0.4, 5.0);
  EXPECT_LT(*view.lowest_visible_z(2.0, 0.0), 0.0);  // the floor at 2 m is in view now
  test::Noise noise(11);
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(noise.uniform() * 5.0, noise.symmetric(1.0), noise.uniform() * 1.5 - 0.3);
    const bool expected = view_projects_inside(mount.optical_in_base, frame.fx, frame.cx, frame.cy, 320, 240, p, 0.4, 5.0);
    ASSERT_EQ(view.in_view(p), expected) << p.transpose();
    inside += expected;
    // in_view is exactly "within the visible heights at its (x, y)".
    const auto heights = view.visible_heights(p.x(), p.y());
    ASSERT_EQ(expected, heights && p.z() >= heights->min_z_m - 1e-9 && p.z() <= heights->max_z_m + 1e-9) << p.transpose();
  }
  EXPECT_GT(inside, 100);
}

TEST(CameraView, FromTheFrameAgreesWithTheMountWithinAPixelAndRefusesNoIntrinsics) {
  drivers::StereoFrame frame;
  frame.width = 320, frame.height = 240;
  frame.fx = frame.fy = 160.0 / std::tan(10.0 * std::numbers::pi / 180.0);
  frame.cx = 159.5, frame.cy = 119.5;
  frame.baseline_m = 0.12;
  const CameraView a = CameraView::from_frame(CameraMount{}, frame, 0.4, 5.0);
  const CameraView b = CameraView::from_mount(CameraMount{}, 0.4, 5.0);
  const double pixel_at_2m = 2.01 / frame.fx;
  EXPECT_NEAR(*a.lowest_visible_z(2.0, 0.0), *b.lowest_visible_z(2.0, 0.0), pixel_at_2m);
  EXPECT_NEAR(*a.highest_visible_z(2.0, 0.1), *b.highest_visible_z(2.0, 0.1), pixel_at_2m);
  EXPECT_THROW(CameraView::from_frame(CameraMount{}, drivers::StereoFrame{}, 0.4, 5.0), std::invalid_argument);
  EXPECT_THROW(CameraView(Eigen::Isometry3d::Identity(), 0.1, 0.2, 0.1, -0.1, 0.1, 0.4, 5.0), std::invalid_argument);
  EXPECT_THROW(CameraView(Eigen::Isometry3d::Identity(), 0.1, -0.1, 0.1, -0.1, 0.1, 5.0, 0.4), std::invalid_argument);
}

TEST(CameraView, TheSensorViewTakesTheFusionsCutsAndTheLasersHeight) {
  FusionConfig fusion;
  fusion.near_cut_m = 1.0;
  fusion.laser_priority_radius_m = 0.03;
  LaserMount laser;
  laser.translation.z() = 0.3;
  const SensorView s = sensor_view(CameraMount{}, fusion, laser);
  EXPECT_FALSE(s.camera.visible_heights(0.9, 0.0));  // within the 1 m near cut
  EXPECT_TRUE(s.camera.visible_heights(1.2, 0.0));
  ASSERT_TRUE(s.laser_plane_z_m);
  EXPECT_DOUBLE_EQ(*s.laser_plane_z_m, 0.3);
  EXPECT_DOUBLE_EQ(s.laser_priority_radius_m, 0.03);
}

}  // namespace
}  // namespace perception
