#include <gtest/gtest.h>

#include "sim/world.h"
#include "sim/world_model.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

WorldModel load(const std::string& name) { return load_world(test::source_dir() / "worlds" / name, test::repo_resolver()); }

const BodyModel& body(const WorldModel& w, const std::string& name) {
  for (const auto& b : w.bodies) {
    if (b.name == name) return b;
  }
  throw std::runtime_error("no body " + name);
}

// Highest and lowest z of a static body's box shapes.
std::pair<double, double> z_range(const BodyModel& b) {
  double lo = 1e9, hi = -1e9;
  for (const auto& s : b.shapes) {
    const Eigen::Vector3d h = half_extents(s.geometry);
    const double z = (b.pose * s.pose).translation().z();
    lo = std::min(lo, z - h.z());
    hi = std::max(hi, z + h.z());
  }
  return {lo, hi};
}

constexpr double kRobotTop = 0.535;   // m, top of the stereo bar
constexpr double kLaserPlane = 0.357;  // m, horizontal scan plane

TEST(Worlds, LivingRoomHasALowAndAHighTable) {
  const WorldModel w = load("living_room.yaml");
  const auto& low = body(w, "couch_table");
  const Eigen::Vector3d low_top = half_extents(low.shapes[0].geometry);
  const double low_top_bottom = low.shapes[0].pose.translation().z() - low_top.z();
  EXPECT_LT(low_top_bottom, kRobotTop);
  EXPECT_GT(low_top_bottom, kLaserPlane);  // a horizontal scan misses the top
  const auto& high = body(w, "high_table");
  EXPECT_GT(high.shapes[0].pose.translation().z() - half_extents(high.shapes[0].geometry).z(), kRobotTop + 0.1);
}

TEST(Worlds, CansAreDynamicWithTheRightSize) {
  for (const char* name : {"living_room.yaml", "kitchen.yaml", "hall.yaml"}) {
    const WorldModel w = load(name);
    const auto& can = body(w, "can_1");
    EXPECT_FALSE(can.is_static);
    const auto& c = std::get<Cylinder>(can.shapes.at(0).geometry);
    EXPECT_DOUBLE_EQ(c.radius * 2, 0.066);
    EXPECT_DOUBLE_EQ(c.length, 0.12);
  }
}

TEST(Worlds, KitchenDrawerOpensAboveTheLaserPlane) {
  const WorldModel w = load("kitchen.yaml");
  const ModelInstance* cabinet = nullptr;
  for (const auto& m : w.models) cabinet = m.name == "cabinet" ? &m : cabinet;
  ASSERT_NE(cabinet, nullptr);
  const Link& drawer = cabinet->articulation->links.at(1);
  double lo = 1e9, hi = -1e9;
  for (const auto& s : drawer.collisions) {
    lo = std::min(lo, s.pose.translation().z() - half_extents(s.geometry).z());
    hi = std::max(hi, s.pose.translation().z() + half_extents(s.geometry).z());
  }
  EXPECT_GT(lo, kLaserPlane);
  EXPECT_LT(lo, kRobotTop);
}

TEST(Worlds, HallHasADescendingAndAnAscendingStair) {
  const WorldModel w = load("hall.yaml");
  EXPECT_LT(z_range(body(w, "lower_floor")).second, -0.5);
  EXPECT_NEAR(z_range(body(w, "hall_floor")).second, 0.0, 1e-9);
  EXPECT_NEAR(z_range(body(w, "stairs_up")).second, 0.68, 1e-9);
  // The first riser up is a step the Pioneer cannot climb: 17 cm.
  double first_step_top = 1e9;
  for (const auto& s : body(w, "stairs_up").shapes) first_step_top = std::min(first_step_top, s.pose.translation().z() + half_extents(s.geometry).z());
  EXPECT_NEAR(first_step_top, 0.17, 1e-9);
}

TEST(Worlds, EverySceneBuildsIntoABulletWorld) {
  for (const char* name : {"living_room.yaml", "kitchen.yaml", "hall.yaml"}) {
    const WorldModel w = load(name);
    const World world(w, nullptr, {});
    EXPECT_GE(world.body_names().size(), w.bodies.size()) << name;
  }
}

}  // namespace
}  // namespace sim
