// The object-ID pass: visibility and occlusion of named bodies.
#include <gtest/gtest.h>

#include <set>

#include "render/renderer.h"
#include "render_scenes.h"

namespace render {
namespace {

// The robot at the origin facing +x, a can 1.4 m ahead and to the left of
// the mast, so the chase camera looks past the robot at it.
sim::WorldModel can_ahead(bool with_wall) {
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_cylinder(&w, "can", {1.4, 0.35, 0.06}, 0.033, 0.12, "grey");
  if (with_wall) sim::test::add_box(&w, "crate", {1.0, 0.35, 0.2}, {0.2, 0.4, 0.4}, "black");
  return w;
}

TEST(IdPass, CanInFrontOfTheChaseCameraIsVisible) {
  const auto s = test::make_scene(can_ahead(false), true);
  Renderer r(320, 240);
  const int pixels = r.visible_pixels(s.w(), resolve_camera("chase", s.w()), "can");
  EXPECT_GE(pixels, 40);
}

TEST(IdPass, CanBehindACrateIsHidden) {
  const auto s = test::make_scene(can_ahead(true), true);
  Renderer r(320, 240);
  const CameraSpec chase = resolve_camera("chase", s.w());
  EXPECT_EQ(r.visible_pixels(s.w(), chase, "can"), 0);
  EXPECT_GE(r.visible_pixels(s.w(), chase, "crate"), 500);
  // From above the crate no longer hides it.
  EXPECT_GT(r.visible_pixels(s.w(), resolve_camera("top", s.w()), "can"), 0);
}

TEST(IdPass, KitchenCansFromTheWorldCameraAndOneHiddenByACabinet) {
  sim::WorldModel w = test::kitchen();
  // A third can tucked behind the cabinets, against the east wall.
  sim::test::add_cylinder(&w, "can_hidden", {3.0, 0.0, 0.06}, 0.033, 0.12, "can_aluminium");
  const auto s = test::make_scene(std::move(w), true, {-1.0, 0.5, 0.0});
  Renderer r(640, 480);
  const CameraSpec world_cam = resolve_camera("world", s.w());
  const IdImage ids = r.render_ids(s.w(), world_cam);
  EXPECT_GE(ids.count(ids.id_of("can_2")), 40);
  EXPECT_EQ(ids.count(ids.id_of("can_hidden")), 0);
  EXPECT_GT(ids.count(ids.id_of("fridge")), 1000);
  EXPECT_GT(ids.count(ids.id_of(s.w().robot_body_name())), 100);
  // Every id decodes to a body: no blending or dithering smeared the colours.
  std::set<std::uint32_t> seen(ids.ids.begin(), ids.ids.end());
  for (std::uint32_t id : seen) EXPECT_LE(id, ids.bodies.size());
  EXPECT_EQ(r.visible_pixels(s.w(), world_cam, "can_hidden"), 0);
}

TEST(IdPass, StereoCamerasDoNotSeeTheRobot) {
  const auto s = test::make_scene(can_ahead(false), true);
  Renderer r(320, 240);
  EXPECT_EQ(r.visible_pixels(s.w(), resolve_camera("stereo_left", s.w()), s.w().robot_body_name()), 0);
  EXPECT_GT(r.visible_pixels(s.w(), resolve_camera("chase", s.w()), s.w().robot_body_name()), 0);
}

TEST(IdPass, UnknownBodyThrows) {
  const auto s = test::make_scene(can_ahead(false), false);
  Renderer r(64, 48);
  EXPECT_THROW(r.visible_pixels(s.w(), resolve_camera("top", s.w()), "no_such_body"), std::invalid_argument);
}

}  // namespace
}  // namespace render
