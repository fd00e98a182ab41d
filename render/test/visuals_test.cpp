// World::visuals(), what the renderer draws: URDF visuals posed with the
// joints, scene bodies in their material colour.
#include <gtest/gtest.h>

#include "render_scenes.h"

namespace render {
namespace {

std::vector<sim::PlacedVisual> of_body(const sim::World& w, const std::string& body) {
  std::vector<sim::PlacedVisual> out;
  for (const auto& v : w.visuals()) {
    if (v.body == body) out.push_back(v);
  }
  return out;
}

TEST(Visuals, SceneBodiesUseTheirMaterialColour) {
  const auto s = test::make_scene(test::kitchen(), false);
  const auto can = of_body(s.w(), "can_1");
  ASSERT_EQ(can.size(), 1u);
  EXPECT_EQ(can[0].rgba, s.world->materials.at("can_aluminium").rgba);
  EXPECT_TRUE(can[0].pose.translation().isApprox(Eigen::Vector3d(0.5, 1.2, 0.06), 1e-3));
}

TEST(Visuals, DrawerVisualsFollowTheOpeningDrawer) {
  auto s = test::make_scene(test::kitchen(), false);
  const auto closed = of_body(s.w(), "cabinet/drawer");
  ASSERT_EQ(closed.size(), 3u);  // box, front, handle
  s.sim_world->set_joint_target("cabinet", "drawer_joint", 0.3);
  for (int i = 0; i < 1500; ++i) s.sim_world->step();
  const auto open = of_body(s.w(), "cabinet/drawer");
  // The cabinet faces -x: the drawer comes out toward the room.
  EXPECT_NEAR(open[2].pose.translation().x() - closed[2].pose.translation().x(), -0.3, 0.01);
}

TEST(Visuals, RobotLinksFollowTheirJoints) {
  auto s = test::make_scene(test::kitchen(), true);
  const std::string robot = s.w().robot_body_name();
  const std::size_t n = of_body(s.w(), robot).size();
  EXPECT_GE(n, 8u);  // chassis, two wheels, caster, laser mount, laser, mast, stereo bar
  const auto level = of_body(s.w(), robot);
  s.sim_world->set_robot_joint_position("laser_tilt_joint", 0.5);
  const auto tilted = of_body(s.w(), robot);
  int moved = 0;
  for (std::size_t i = 0; i < n; ++i) moved += !level[i].pose.isApprox(tilted[i].pose, 1e-9);
  EXPECT_EQ(moved, 1);  // the laser alone
}

}  // namespace
}  // namespace render
