// The virtual obstacle and structure maps (first paper, section 4) on scenes
// built in the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/world_model.h"
#include "stack_loop.h"
#include "testing/test_paths.h"

namespace nodsim_test {
namespace {

using perception::MapPoint;
using perception::VirtualMapsConfig;
constexpr double kDeg = std::numbers::pi / 180.0;

sim::WorldModel load(const std::string& name) {
  return sim::load_world(sim::test::source_dir() / "worlds" / name, sim::test::repo_resolver());
}

TEST(VirtualMapsInSim, CansAreInTheObstacleMapButNotInTheStructureMap) {
  // The first paper's Figure 6: cans on the floor in front of a wall.
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_box(&w, "wall", {3.05, 0, 1}, {0.1, 8, 2}, "grey");
  sim::test::add_cylinder(&w, "red_can", {1.5, 0.0, 0.0605}, 0.033, 0.12, "grey", true);
  sim::test::add_cylinder(&w, "blue_can", {1.2, -0.6, 0.0605}, 0.033, 0.12, "grey", true);
  MapsLoop loop(w, {}, sim::SensorsConfig{}, VirtualMapsConfig{});
  loop.run_for(1.5);
  for (const char* can : {"red_can", "blue_can"}) {
    const Eigen::Vector3d c = loop.in_base(loop.world().body_state(can).pose.translation());
    const MapPoint& obstacle = loop.toward(loop.maps.obstacles(), c);
    ASSERT_FALSE(obstacle.dummy) << can;
    EXPECT_NEAR(obstacle.d_m, std::hypot(c.x(), c.y()) - 0.033, 0.03) << can;
    EXPECT_LT(obstacle.z_m, 0.13) << can;  // 2.5D: it is a low obstacle
    const MapPoint& structure = loop.toward(loop.maps.structure(), c);
    ASSERT_FALSE(structure.dummy) << can;
    EXPECT_NEAR(structure.x_m, 3.0, 0.03) << can;  // the wall behind it
  }
}

TEST(VirtualMapsInSim, FlatFloorStaysOutOfTheObstacleMap) {
  sim::WorldModel w = sim::test::empty_room();
  MapsLoop loop(w, {}, sim::SensorsConfig{}, VirtualMapsConfig{});
  loop.run_for(1.5);
  EXPECT_GT(loop.scans, 100);
  EXPECT_EQ(loop.maps.obstacles().measured(), 0);
  EXPECT_GT(loop.maps.structure().measured(), 150);  // the floor is structure until something farther replaces it
}

// The low-object rule (section 4.2's neighbourhood, floor_classifier.h) on
// noisy scans for long: no phantom within 5 m over 5 x 10 s of nodding
// (about 3,700 scans; at 5 sigma one appeared at 1.35 m in 100 s).
VirtualMapsConfig with_low_objects() {
  VirtualMapsConfig c;
  c.floor.low_objects = true;
  return c;
}

TEST(VirtualMapsInSim, NoPhantomLowObjectsOnAFlatFloorOverLongRuns) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    MapsLoop loop(sim::test::empty_room(), {}, sim::SensorsConfig{}, with_low_objects(), seed);
    for (int k = 0; k < 20; ++k) {
      loop.run_for(0.5);
      for (int b = 0; b < loop.maps.obstacles().size(); ++b) {
        const MapPoint& q = loop.maps.obstacles().at(b);
        EXPECT_TRUE(q.dummy || q.d_m > 5.0) << "seed " << seed << " at " << 0.5 * (k + 1) << " s: " << q.x_m << ", " << q.y_m << ", z " << q.z_m;
      }
    }
  }
}

// The smallest object the obstacle map holds, a 20 x 30 cm slab 1 m and 2 m
// ahead: by height alone (epsilon_z = 2.5 cm) nothing under 2.5 cm; by the
// neighbourhood 1 cm at both, in 2 s of nodding, for every seed (issue 16;
// measured: 0.8 cm 2 of 5 at 1 m, 5 of 5 at 2 m; 0.6 cm 2 of 5 at 2 m).
// A 3 cm object is an obstacle either way; 4 mm stays floor.
TEST(VirtualMapsInSim, LowObjectsDownToACentimetreAreObstacles) {
  for (double ahead : {1.0, 2.0}) {
    for (const auto& [height, found] : {std::pair{0.004, false}, {0.01, true}, {0.015, true}, {0.03, true}}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        sim::WorldModel w = sim::test::empty_room();
        sim::test::add_box(&w, "slab", {ahead + 0.1, 0.0, height / 2}, {0.2, 0.3, height}, "grey");
        MapsLoop loop(w, {}, sim::SensorsConfig{}, with_low_objects(), seed);
        loop.run_for(2.0);
        const double miss = MapsLoop::nearest(loop.maps.obstacles(), loop.in_base({ahead + 0.1, 0.0, 0.0}));
        EXPECT_EQ(miss < 0.2, found) << height << " m tall, " << ahead << " m ahead, seed " << seed << ": nearest obstacle point " << miss << " m off";
      }
    }
    // Height alone (the rule off) misses the 1.5 cm slab.
    VirtualMapsConfig height_only;
    height_only.floor.low_objects = false;
    sim::WorldModel w = sim::test::empty_room();
    sim::test::add_box(&w, "slab", {ahead + 0.1, 0.0, 0.0075}, {0.2, 0.3, 0.015}, "grey");
    MapsLoop loop(w, {}, sim::SensorsConfig{}, height_only);
    loop.run_for(2.0);
    EXPECT_GT(MapsLoop::nearest(loop.maps.obstacles(), loop.in_base({ahead + 0.1, 0.0, 0.0})), 0.2) << ahead;
  }
}

TEST(VirtualMapsInSim, AnOpenDrawerAboveTheScanPlaneIsAnObstacle) {
  sim::WorldModel w = load("kitchen.yaml");
  for (auto& m : w.models) {
    if (m.name == "cabinet") m.initial_positions.at(0) = 0.40;
  }
  const double drawer_front = 2.72 - 0.275 - 0.40;  // world x of the open drawer's face
  const double cabinet_front = 2.72 - 0.275;
  const sim::RobotPlacement start{{1.2, 0.0, 0.0}, 0.0};
  // 3D: nodding.
  MapsLoop nodding(w, start, sim::SensorsConfig{}, VirtualMapsConfig{});
  nodding.run_for(1.5);
  const MapPoint& seen = nodding.maps.obstacles().at(nodding.maps.obstacles().bin_of(0.0));
  ASSERT_FALSE(seen.dummy);
  EXPECT_NEAR(seen.x_m, drawer_front - 1.2, 0.03);
  EXPECT_GT(seen.z_m, 0.44);  // measured on the drawer, above the scan plane
  // 2D: the scanner held horizontal sees only the cabinet front below it.
  sim::SensorsConfig fixed;
  fixed.laser.servo.pitch_min_rad = fixed.laser.servo.pitch_max_rad = 0.0;
  MapsLoop flat(w, start, fixed, VirtualMapsConfig{});
  flat.run_for(0.5);
  const MapPoint& missed = flat.maps.obstacles().at(flat.maps.obstacles().bin_of(0.0));
  ASSERT_FALSE(missed.dummy);
  EXPECT_NEAR(missed.x_m, cabinet_front - 1.2, 0.03);
}

TEST(VirtualMapsInSim, AHighTableTopDoesNotBlockButItsLegsDo) {
  sim::WorldModel w = load("living_room.yaml");
  // Look up far enough to see the top (0.72 m) as well.
  sim::SensorsConfig tall;
  tall.laser.servo.pitch_min_rad = -25 * kDeg;
  const sim::RobotPlacement start{{-1.3, -1.2, 0.0}, 0.0};
  MapsLoop loop(w, start, tall, VirtualMapsConfig{});
  loop.run_for(2.0);
  EXPECT_GT(loop.seen_above_corridor, 20);  // the top was measured, and left out
  // Straight ahead, between the legs, nothing within the table's length.
  const MapPoint& ahead = loop.maps.obstacles().at(loop.maps.obstacles().bin_of(0.0));
  EXPECT_TRUE(ahead.dummy || ahead.d_m > 2.6) << ahead.d_m;
  // The front legs are there.
  for (const double dy : {0.45, -0.45}) {
    const Eigen::Vector3d leg = loop.in_base({0.5 - 0.75, -1.2 + dy, 0.36});
    const MapPoint& p = loop.toward(loop.maps.obstacles(), leg);
    ASSERT_FALSE(p.dummy) << dy;
    EXPECT_NEAR(p.d_m, std::hypot(leg.x(), leg.y()) - 0.02, 0.03) << dy;
  }
}

TEST(VirtualMapsInSim, ADescendingStairIsAnArtificialObstacleAtItsEdge) {
  sim::WorldModel w = load("hall.yaml");
  MapsLoop loop(w, {{1.4, 0.0, 0.0}, 0.0}, sim::SensorsConfig{}, VirtualMapsConfig{});
  loop.drive(0.1, 0.0);  // approaching slowly samples the edge at many distances
  loop.run_for(4.0);
  loop.drive(0.0, 0.0);
  loop.run_for(0.5);
  const double edge = 3.0 - loop.world().robot_state().pose.translation().x();
  const MapPoint& p = loop.maps.obstacles().at(loop.maps.obstacles().bin_of(0.0));
  ASSERT_FALSE(p.dummy);
  EXPECT_NEAR(p.x_m, edge, 0.05);
  EXPECT_NEAR(p.z_m, 0.0, 1e-9);  // on the floor plane: where the beam crossed it
}

TEST(VirtualMapsInSim, TheEdgeOfAFloorOverAVoidIsAnArtificialObstacle) {
  // The room's floor ends at x = 10 m with nothing below: the beams past the
  // edge never return. Those that should have met the floor within 1.5 m
  // mark the drop where they would have (section 4.2's trick, for a drop
  // too deep to measure).
  MapsLoop loop(sim::test::empty_room(), {{9.0, 0.0, 0.0}, 0.0}, sim::SensorsConfig{}, VirtualMapsConfig{});
  loop.run_for(1.0);
  EXPECT_LT(MapsLoop::nearest(loop.maps.obstacles(), loop.in_base({10.0, 0.0, 0.0})), 0.04);
  int on_edge = 0, bins = 0;
  for (int deg = -30; deg <= 30; ++deg, ++bins) {  // the edge, 1 m ahead of base_link
    const MapPoint& p = loop.maps.obstacles().at(loop.maps.obstacles().bin_of(deg * kDeg));
    on_edge += !p.dummy && p.x_m > 0.99 && p.x_m < 1.06 && std::fabs(p.z_m) < 1e-9;
  }
  EXPECT_GE(on_edge, bins * 9 / 10);  // a bin now and then shares its beam with a neighbour
  EXPECT_TRUE(loop.maps.obstacles().at(loop.maps.obstacles().bin_of(std::numbers::pi - 0.01)).dummy);  // nothing behind
}

TEST(VirtualMapsInSim, WallsAppearInTheStructureMap) {
  sim::WorldModel w = load("living_room.yaml");
  MapsLoop loop(w, {{-1.0, 0.0, 0.0}, 0.0}, sim::SensorsConfig{}, VirtualMapsConfig{});
  loop.run_for(1.5);
  int on_wall = 0, bins = 0;
  for (int deg = -60; deg <= 25; ++deg) {  // the couch hides the wall beyond 30 deg left
    const MapPoint& p = loop.maps.structure().at(loop.maps.structure().bin_of(deg * kDeg));
    ++bins;
    if (p.dummy) continue;
    const Eigen::Vector3d q = loop.world().robot_state().pose * Eigen::Vector3d(p.x_m, p.y_m, p.z_m);
    on_wall += std::fabs(q.x() - 4.0) < 0.05 || std::fabs(q.y() + 2.5) < 0.05;
  }
  EXPECT_GE(on_wall, bins * 9 / 10);
}

TEST(VirtualMapsInSim, TheObstacleMapFollowsA120DegreeTurnWithNoisyOdometryAndKeepsWhatItCannotSee) {
  sim::WorldModel w = sim::test::empty_room();
  sim::test::add_box(&w, "crate", {1.2, 0.0, 0.15}, {0.3, 0.3, 0.3}, "grey");
  w.bodies.back().is_static = false;  // so that it can be taken away below
  w.bodies.back().mass_kg = 5.0;
  VirtualMapsConfig maps;
  maps.obstacle_map.max_transformations = 300;  // 4 s at 75 Hz
  sim::SensorsConfig sensors;  // default odometry slip and drift
  MapsLoop loop(w, {}, sensors, maps);
  loop.run_for(1.0);
  loop.drive(0.0, 0.6);
  loop.run_for(3.49);  // about 120 deg with the ramps
  loop.drive(0.0, 0.0);
  loop.run_for(0.3);
  const Eigen::Vector3d face{1.05, 0.0, 0.15};  // the crate's near face centre (world)
  const Eigen::Vector3d crate = loop.in_base(face);
  ASSERT_LT(std::atan2(crate.y(), crate.x()), -100 * kDeg);  // behind the scanner's 180 deg now
  EXPECT_LT(MapsLoop::nearest(loop.maps.obstacles(), crate), 0.10);  // the stated tolerance
  // Turning on slowly keeps transforming, past max_transformations (300
  // scans: 4 s), but no beam can reach behind the scanner: the crate stays.
  loop.drive(0.0, 0.05);
  loop.run_for(8.0);
  EXPECT_LT(MapsLoop::nearest(loop.maps.obstacles(), loop.in_base(face)), 0.12) << "forgotten though unseen";
  // Taken away, its place comes back into view when the robot turns back:
  // seen free, the old points go (section 4.4.2's dynamic obstacles).
  loop.loop.world().set_body_pose("crate", Eigen::Isometry3d(Eigen::Translation3d(-6.0, 6.0, 0.15)));
  loop.drive(0.0, -0.6);
  loop.run_for(3.0);
  loop.drive(0.0, 0.0);
  loop.run_for(1.0);
  const Eigen::Vector3d place = loop.in_base(face);
  ASSERT_LT(std::fabs(std::atan2(place.y(), place.x())), 45 * kDeg);  // in front again
  EXPECT_GT(MapsLoop::nearest(loop.maps.obstacles(), place), 0.5);
}

TEST(VirtualMapsInSim, EveryScanWhileDrivingSeesAPoseShift) {
  // Odometry at 50 Hz, scans at 75 Hz: with the latest reading a third of
  // the scans would repeat the previous pose; interpolated at each scan's
  // centre beam, none does.
  MapsLoop loop(sim::test::empty_room(), {}, sim::SensorsConfig{}, VirtualMapsConfig{});
  loop.drive(0.3, 0.0);
  loop.run_for(0.5);
  loop.zero_shifts = 0;
  const int before = loop.scans;
  loop.run_for(2.0);
  EXPECT_NEAR(loop.scans - before, 150, 1);
  EXPECT_EQ(loop.zero_shifts, 0);
}

TEST(VirtualMapsInSim, WhileDrivingASeenFreePlaceIsForgottenAfterNScans) {
  // A can in view for the first 0.6 s (more than one nod), then gone; the
  // robot drives on slowly toward its place, which stays in view. With
  // N = 150 (2 s of scans) every old point goes within N scans of the
  // can's last sighting plus one nod (0.53 s): by 3.2 s. With the latest
  // odometry reading, a third of the scans transformed nothing and the
  // first points went only after 1.5 N scans (3 s after they were seen).
  sim::WorldModel w = sim::test::empty_room();
  const Eigen::Vector3d can{1.5, 0.0, 0.0605};
  sim::test::add_cylinder(&w, "can", can, 0.033, 0.12, "grey", true);
  VirtualMapsConfig maps;
  maps.obstacle_map.max_transformations = 150;
  MapsLoop loop(w, {}, sim::SensorsConfig{}, maps);
  loop.drive(0.1, 0.0);
  loop.run_for(0.6);
  ASSERT_LT(MapsLoop::nearest(loop.maps.obstacles(), loop.in_base(can)), 0.05);
  loop.loop.world().set_body_pose("can", Eigen::Isometry3d(Eigen::Translation3d(-6.0, 6.0, 0.0605)));
  loop.run_for(1.3);  // t = 1.9 s: no point is 150 scans old yet
  EXPECT_LT(MapsLoop::nearest(loop.maps.obstacles(), loop.in_base(can)), 0.05);
  loop.run_for(1.3);  // t = 3.2 s
  EXPECT_GT(MapsLoop::nearest(loop.maps.obstacles(), loop.in_base(can)), 0.5);
}

}  // namespace
}  // namespace nodsim_test
