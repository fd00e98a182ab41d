// The renderer's depth against the ray-cast stereo sensor (noise off).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/renderer.h"
#include "render_scenes.h"
#include "sim/random_stream.h"
#include "sim/ray_caster.h"
#include "sim/stereo_camera.h"

namespace render {
namespace {

TEST(Depth, LeftStereoCameraMatchesTheRayCasterInTheKitchen) {
  sim::WorldModel w = test::kitchen();
  // Every surface textured, so the sensor gives depth on the white cabinets too;
  // round things in view, as their tessellation is what this checks hardest.
  for (auto& [name, m] : w.materials) m.textureless = false;
  sim::test::add_cylinder(&w, "can_on_stand", {1.9, 0.12, 0.55}, 0.033, 0.12, "can_aluminium");
  test::add_sphere(&w, "ball", {1.7, -0.15, 0.42}, 0.06, "pine");
  const auto s = test::make_scene(std::move(w), true, {0.8, 0.0, 0.0});

  sim::StereoConfig quiet;
  quiet.disparity_sigma_px = 0.0;
  quiet.speckle_rate = 0.0;
  quiet.subpixel_steps = 1 << 16;  // disparity steps far below the 1 cm this checks
  sim::RayCaster caster(s.w(), {s.w().robot_body_name()});
  sim::StereoCamera sensor(quiet, s.w(), sim::RandomStream(7));
  const drivers::StereoFrame frame = sensor.capture(s.w(), caster, 1);

  Renderer r(quiet.width, quiet.height);
  const DepthImage depth = r.render_depth(s.w(), resolve_camera("stereo_left", s.w(), quiet));
  ASSERT_EQ(depth.depth_m.size(), frame.cloud.points.size());
  int both = 0, agree = 0;
  for (std::size_t i = 0; i < depth.depth_m.size(); ++i) {
    const float ray_z = frame.cloud.points[i].z;
    if (!std::isfinite(ray_z) || !std::isfinite(depth.depth_m[i])) continue;
    ++both;
    agree += std::fabs(ray_z - depth.depth_m[i]) <= 0.01f;
  }
  // Most of the image: the view is full of cabinet front, can and ball.
  EXPECT_GT(both, quiet.width * quiet.height / 2);
  std::printf("depth: %d of %d common pixels within 1 cm\n", agree, both);
  EXPECT_GE(agree, 0.99 * both) << agree << " of " << both << " pixels within 1 cm";
}

TEST(Depth, WallAtKnownDistanceAndNothingIsNaN) {
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_box(&w, "wall", {3.05, 0, 1}, {0.1, 8, 2}, "grey");
  const auto s = test::make_scene(std::move(w), false);
  CameraSpec c;
  c.name = "level";
  c.pose.linear() << 0, 0, 1,  //
      -1, 0, 0,                //
      0, -1, 0;                // looking along +x
  c.pose.translation() = Eigen::Vector3d(0, 0, 1.0);
  c.hfov_deg = 40;
  Renderer r(80, 60);
  const DepthImage d = r.render_depth(s.w(), c);
  EXPECT_NEAR(d.depth_m[30 * 80 + 40], 3.0, 1e-3);
  EXPECT_NEAR(d.depth_m[0], 3.0, 1e-3);  // depth is along the axis, not along the ray
  c.pose.linear() << 0, 0, -1,  //
      1, 0, 0,                  //
      0, -1, 0;                 // looking along -x: nothing but the floor's far edge
  c.pose.translation() = Eigen::Vector3d(0, 0, 5.0);
  const DepthImage up = r.render_depth(s.w(), c);
  EXPECT_TRUE(std::isnan(up.depth_m[0]));  // top row looks over the floor's edge
}

}  // namespace
}  // namespace render
