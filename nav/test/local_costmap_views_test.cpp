// The costmap's observations per sensor (issue 13, item 3): persistence only
// where a sensor observes, clearing rays by height, laser points marking the
// bands below them. Each behaviour is checked against the single-cloud
// update() (one observation that sees everything: the old costmap, unchanged)
// fed the same points, which shows the old failure in the same test.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "depth_sensor.h"
#include "nav/local_costmap.h"
#include "nav/sensor_view.h"

namespace nav {
namespace {

using drivers::Pose2D;
using drivers::seconds_to_ns;

// The Pioneer's left camera: optical frame (z forward, x right, y down) at
// (-0.01, 0.06, 0.522) in base_link, 20 x 15 deg, 0.4-5 m (the fusion's cuts).
CameraView views_camera() {
  CameraView c;
  Eigen::Matrix3d r;
  r << 0, 0, 1,  //
      -1, 0, 0,  //
      0, -1, 0;
  c.optical_in_base.linear() = r;
  c.optical_in_base.translation() = Eigen::Vector3d(-0.01, 0.06, 0.522);
  return c;
}
const Eigen::Vector3f kViewsCameraOrigin(-0.01f, 0.06f, 0.522f);
const Eigen::Vector3f kViewsLaserOrigin(0.12f, 0.0f, 0.357f);

// A vertical face of points at x, y0..y1, z0..z1, 1 cm apart (base_link).
std::vector<Eigen::Vector3f> views_face(double x, double y0, double y1, double z0, double z1) {
  std::vector<Eigen::Vector3f> out;
  for (double y = y0; y <= y1 + 1e-9; y += 0.01) {
    for (double z = z0; z <= z1 + 1e-9; z += 0.01) out.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  }
  return out;
}
// A laser line: points at the laser's height along y at x.
std::vector<Eigen::Vector3f> views_laser_line(double x, double y0, double y1) { return views_face(x, y0, y1, 0.357, 0.357); }

// A 10 m window: room for the camera's 3 m and a wall behind.
LocalCostmap views_map() {
  LocalCostmapConfig c;
  c.width_m = 10.0;
  c.height_m = 10.0;
  return LocalCostmap(c);
}
bool views_marked(const LocalCostmap& map, std::size_t layer, double x, double y) {
  int ix = 0;
  int iy = 0;
  return map.world_to_cell(x, y, &ix, &iy) && map.last_seen_ns(layer, ix, iy) != LocalCostmap::kNever;
}

CostmapObservation views_camera_obs(std::vector<Eigen::Vector3f> points) {
  return {std::move(points), kViewsCameraOrigin, SensorView::camera(views_camera())};
}
CostmapObservation views_laser_obs(std::vector<Eigen::Vector3f> points) {
  return {std::move(points), kViewsLaserOrigin, SensorView::planar_laser(PlanarLaserView{})};
}
// The old stack's call: both clouds in one, rays from the camera.
void views_old_update(LocalCostmap* map, const std::vector<CostmapObservation>& obs, const Pose2D& pose, drivers::TimeNs t) {
  std::vector<Eigen::Vector3f> all;
  for (const auto& o : obs) all.insert(all.end(), o.points_base.begin(), o.points_base.end());
  map->update(all, kViewsCameraOrigin, pose, t);
}

TEST(SensorView, ALaserObservesItsPlaneInItsApertureAndRange) {
  const SensorView v = SensorView::planar_laser(PlanarLaserView{});
  EXPECT_TRUE(v.observes(2.0, 0.0, 0.30, 0.40, 0.0));
  EXPECT_TRUE(v.observes(2.0, 0.0, 0.0, 0.31, 0.05));   // within the tolerance below the plane
  EXPECT_FALSE(v.observes(2.0, 0.0, 0.0, 0.25, 0.05));  // a low box: under the plane
  EXPECT_FALSE(v.observes(2.0, 0.0, 0.45, 0.46, 0.05)); // a table top: over it
  EXPECT_FALSE(v.observes(-1.0, 0.0, 0.35, 0.36, 0.0)); // behind the +-90 deg fan
  EXPECT_TRUE(v.observes(0.12, 3.0, 0.35, 0.36, 0.0));  // at +90 deg
  EXPECT_FALSE(v.observes(9.0, 0.0, 0.35, 0.36, 0.05)); // beyond 8 m
  EXPECT_TRUE(SensorView::everything().observes(-50.0, 0.0, 9.0, 9.0, 0.0));
}

TEST(SensorView, ACameraObservesItsFrustum) {
  const SensorView v = SensorView::camera(views_camera());
  EXPECT_TRUE(v.observes(3.0, 0.06, 0.5, 0.5, 0.0));    // on the axis
  EXPECT_TRUE(v.observes(3.0, 0.06, 0.0, 0.2, 0.0));    // the lowest ray at 3 m is at 0.522 - 0.132 * 3 = 0.126 m
  EXPECT_FALSE(v.observes(1.5, 0.06, 0.0, 0.2, 0.0));   // at 1.5 m it is at 0.32 m: a low box is out of view
  EXPECT_TRUE(v.observes(1.5, 0.06, 0.0, 0.4, 0.0));
  EXPECT_FALSE(v.observes(3.0, 1.0, 0.5, 0.5, 0.0));    // 18 deg to the side: outside +-10 deg
  EXPECT_TRUE(v.observes(3.0, 0.06 + 3.01 * std::tan(0.17), 0.5, 0.5, 0.0));
  EXPECT_FALSE(v.observes(0.3, 0.06, 0.52, 0.52, 0.0)); // nearer than the near cut
  EXPECT_FALSE(v.observes(5.5, 0.06, 0.52, 0.52, 0.0)); // beyond the far cut
  EXPECT_FALSE(v.observes(-3.0, 0.06, 0.52, 0.52, 0.0));
  EXPECT_TRUE(v.observes(5.5, 0.06, 0.52, 0.52, 0.6));  // the tolerance grows the frustum
}

TEST(SensorView, ViewsFromTheSensorsMessages) {
  drivers::StereoFrame f;
  f.width = 320;
  f.height = 240;
  f.fx = f.fy = 160.0 / std::tan(10.0 * std::numbers::pi / 180.0);
  const CameraView c = camera_view(f, views_camera().optical_in_base, 0.4, 5.0);
  EXPECT_NEAR(c.hfov_rad, 20.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(c.vfov_rad, CameraView{}.vfov_rad, 1e-12);
  drivers::LaserScan s;
  s.angle_min_rad = -std::numbers::pi / 2;
  s.angle_increment_rad = std::numbers::pi / 180;
  s.ranges_m.assign(181, 1.0f);
  s.range_max_m = 8.0;
  const PlanarLaserView l = planar_laser_view(s, {0.12, 0.0, 0.357});
  EXPECT_NEAR(l.angle_max_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(l.range_m, 8.0);
  EXPECT_THROW(SensorView::camera(CameraView{.hfov_rad = 0.0}), std::invalid_argument);
}

// Item 2. A box below the laser plane, seen by the camera from 3 m, leaves
// the camera's view as the robot comes within 1.5 m of it; the laser passes
// over it. After the 5 s persistence the old costmap has forgotten it.
TEST(LocalCostmapViews, AMarkNoSensorObservesIsKept) {
  LocalCostmap map = views_map();
  LocalCostmap old = views_map();
  const std::vector<CostmapObservation> first = {views_camera_obs(views_face(3.0, -0.1, 0.1, 0.13, 0.2)),
                                                 views_laser_obs(views_laser_line(4.5, -1.0, 1.0))};
  map.update(first, {}, 0);
  views_old_update(&old, first, {}, 0);
  ASSERT_EQ(map.layer_cost_at(0, 3.0, 0.0), kCostLethal);
  ASSERT_EQ(old.layer_cost_at(0, 3.0, 0.0), kCostLethal);
  for (int k = 1; k <= 40; ++k) {  // 8 s at 5 Hz, driving to x = 1.5 in the first 2 s
    const Pose2D pose{std::min(1.5, 0.15 * k), 0.0, 0.0};
    const std::vector<CostmapObservation> obs = {views_camera_obs({}),
                                                 views_laser_obs(views_laser_line(4.5 - pose.x_m, -1.0, 1.0))};
    map.update(obs, pose, seconds_to_ns(0.2 * k));
    views_old_update(&old, obs, pose, seconds_to_ns(0.2 * k));
  }
  EXPECT_EQ(map.layer_cost_at(0, 3.0, 0.0), kCostLethal);
  EXPECT_EQ(old.layer_cost_at(0, 3.0, 0.0), kCostFree);  // the old failure: gone, and the robot drives into it
}

// Item 2, inside the view: Table 1's 5 s still hold where the camera looks.
TEST(LocalCostmapViews, AMarkASensorObservesIsForgottenAfterThePersistence) {
  LocalCostmap map = views_map();
  map.update({views_camera_obs(views_face(3.0, -0.1, 0.1, 0.13, 0.2))}, {}, 0);
  // The camera keeps looking at the place (nothing there any more: it sees a
  // face behind it, high enough that its rays pass over the mark); the laser
  // passes over it.
  const std::vector<CostmapObservation> obs = {views_camera_obs(views_face(4.5, -0.3, 0.3, 0.45, 0.55)), views_laser_obs({})};
  map.update(obs, {}, seconds_to_ns(5.0));
  EXPECT_EQ(map.layer_cost_at(0, 3.0, 0.0), kCostLethal);
  map.update(obs, {}, seconds_to_ns(5.2));
  EXPECT_EQ(map.layer_cost_at(0, 3.0, 0.0), kCostFree);
  // A camera with no return in that bearing has not observed it (no depth:
  // unknown), nor one whose returns there stop short of it (hidden).
  LocalCostmap no_return = views_map();
  no_return.update({views_camera_obs(views_face(3.0, -0.1, 0.1, 0.13, 0.2))}, {}, 0);
  no_return.update({views_camera_obs({})}, {}, seconds_to_ns(5.2));
  EXPECT_EQ(no_return.layer_cost_at(0, 3.0, 0.0), kCostLethal);
  LocalCostmap hidden = views_map();
  hidden.update({views_camera_obs(views_face(3.0, -0.1, 0.1, 0.13, 0.2))}, {}, 0);
  hidden.update({views_camera_obs(views_face(2.0, -0.3, 0.3, 0.45, 0.55))}, {}, seconds_to_ns(5.2));
  EXPECT_EQ(hidden.layer_cost_at(0, 3.0, 0.0), kCostLethal);
  // With no observation at all nothing is observed: nothing is forgotten.
  LocalCostmap blind = views_map();
  blind.update({views_camera_obs(views_face(3.0, -0.1, 0.1, 0.13, 0.2))}, {}, 0);
  blind.update(std::vector<CostmapObservation>{}, {}, seconds_to_ns(10.0));
  EXPECT_EQ(blind.layer_cost_at(0, 3.0, 0.0), kCostLethal);
}

// Item 3. A table top at 0.45 m (the upper band), seen by the camera; then
// the level laser's rays at 0.357 m pass under it to a wall behind.
TEST(LocalCostmapViews, ALevelLaserRayUnderATableTopLeavesIt) {
  LocalCostmap map = views_map();
  LocalCostmap old = views_map();
  std::vector<Eigen::Vector3f> top;
  for (double x = 2.0; x <= 2.5 + 1e-9; x += 0.02) {
    for (const auto& p : views_face(x, -0.3, 0.3, 0.45, 0.45)) top.push_back(p);
  }
  map.update({views_camera_obs(top)}, {}, 0);
  views_old_update(&old, {views_camera_obs(top)}, {}, 0);
  ASSERT_EQ(map.layer_cost_at(1, 2.225, 0.025), kCostLethal);
  const std::vector<CostmapObservation> laser = {views_laser_obs(views_laser_line(4.0, -1.0, 1.0))};
  map.update(laser, {}, seconds_to_ns(0.2));
  views_old_update(&old, laser, {}, seconds_to_ns(0.2));
  EXPECT_EQ(map.layer_cost_at(1, 2.225, 0.025), kCostLethal);
  EXPECT_EQ(old.layer_cost_at(1, 2.225, 0.025), kCostFree);  // the old failure: the top erased
  // A camera ray over the top (to a wall point behind at the top's height:
  // it passes the top at 0.48 m) leaves it; one through the top's height (to
  // a wall point at 0.393 m) clears it.
  map.update({views_camera_obs(views_face(4.0, 0.0, 0.05, 0.45, 0.45))}, {}, seconds_to_ns(0.4));
  EXPECT_TRUE(views_marked(map, 1, 2.225, 0.025));
  map.update({views_camera_obs(views_face(4.0, 0.0, 0.05, 0.393, 0.393))}, {}, seconds_to_ns(0.6));
  EXPECT_FALSE(views_marked(map, 1, 2.225, 0.025));
  EXPECT_TRUE(views_marked(map, 1, 2.225, 0.275));  // off those rays
}

// A camera ray grazing over a box's top (to a wall point at 0.70 m behind it,
// passing the box at 0.61 m) leaves the box: only a ray through the marked
// heights clears. (Grown by 5 cm, such rays opened a ring of 0.6 m boxes.)
TEST(LocalCostmapViews, ARayGrazingOverATopLeavesIt) {
  LocalCostmap map = views_map();
  map.update({views_camera_obs(views_face(2.0, -0.1, 0.1, 0.30, 0.59))}, {}, 0);
  map.update({views_camera_obs(views_face(4.0, -0.1, 0.1, 0.70, 0.70))}, {}, seconds_to_ns(0.2));
  EXPECT_TRUE(views_marked(map, 1, 2.0, 0.0));
}

// Item 3. A low box seen from 3 m has moved away: the camera's rays to the
// foot of a wall behind its place (0.035 m high at 4.5 m) pass through its
// heights and clear it; a ray over it (the laser's) does not.
TEST(LocalCostmapViews, ACameraRayThroughAMovedBoxClearsIt) {
  LocalCostmap map = views_map();
  map.update({views_camera_obs(views_face(3.0, -0.1, 0.1, 0.13, 0.2))}, {}, 0);
  map.update({views_laser_obs(views_laser_line(4.5, -1.0, 1.0))}, {}, seconds_to_ns(0.2));
  ASSERT_TRUE(views_marked(map, 0, 3.025, 0.025));
  map.update({views_camera_obs(views_face(4.5, -0.2, 0.2, 0.035, 0.035))}, {}, seconds_to_ns(0.4));
  EXPECT_FALSE(views_marked(map, 0, 3.025, 0.025));
}

// Rays are deduplicated by end cell and height bin: two rays to one cell at
// two heights clear what each passes through.
TEST(LocalCostmapViews, RaysToOneCellAtTwoHeightsEachClear) {
  LocalCostmapConfig config;
  LocalCostmap map(config);
  const Eigen::Vector3f origin(0.0f, 0.0f, 0.5f);
  const SensorView view = SensorView::camera(CameraView{});  // a level camera at the origin, looking down x
  map.update({{{Eigen::Vector3f(1.025f, 0.025f, 0.45f), Eigen::Vector3f(1.525f, 0.025f, 0.2f)}, origin, view}}, {}, 0);
  ASSERT_EQ(map.layer_cost_at(1, 1.025, 0.025), kCostLethal);
  ASSERT_EQ(map.layer_cost_at(0, 1.525, 0.025), kCostLethal);
  // Both end in the cell at x = 2.025 (at 0.40 and 0.10 m): one passes
  // x = 1.025 at 0.45 m and x = 1.525 at 0.43 m, the other x = 1.525 at
  // 0.2 m and x = 1.025 at 0.30 m.
  const auto z_at = [](double x_end, double x, double h) { return static_cast<float>(0.5 + (h - 0.5) * x_end / x); };
  map.update({{{Eigen::Vector3f(2.025f, 0.025f, z_at(2.025, 1.025, 0.45)), Eigen::Vector3f(2.025f, 0.025f, z_at(2.025, 1.525, 0.2))},
               origin, view}},
             {}, 1);
  EXPECT_EQ(map.layer_cost_at(1, 1.025, 0.025), kCostFree);
  EXPECT_EQ(map.layer_cost_at(0, 1.525, 0.025), kCostFree);
}

// Item 4. A laser return marks the base band below it too: a laser-only
// obstacle beside the chassis but clear of the mast collides.
TEST(LocalCostmapViews, ALaserPointMarksTheBandsBelowIt) {
  LocalCostmap map = views_map();
  LocalCostmap old = views_map();
  const std::vector<CostmapObservation> obs = {views_laser_obs({Eigen::Vector3f(1.025f, 0.175f, 0.357f)})};
  map.update(obs, {}, 0);
  views_old_update(&old, obs, {}, 0);
  EXPECT_EQ(map.layer_cost_at(1, 1.025, 0.175), kCostLethal);
  EXPECT_EQ(map.layer_cost_at(0, 1.025, 0.175), kCostLethal);
  EXPECT_EQ(old.layer_cost_at(0, 1.025, 0.175), kCostFree);
  int ix = 0;
  int iy = 0;
  ASSERT_TRUE(map.world_to_cell(1.025, 0.175, &ix, &iy));
  const std::pair<float, float> z = map.marked_heights_m(0, ix, iy);
  EXPECT_FLOAT_EQ(z.first, 0.03f);
  EXPECT_FLOAT_EQ(z.second, 0.357f);
  // The robot at (1.025, 0): the point is 0.175 m to its left, inside the
  // chassis (|y| < 0.19), outside the mast (|y| < 0.10).
  const Pose2D beside{1.025, 0.0, 0.0};
  EXPECT_TRUE(map.layer_footprint_in_collision(0, beside));
  EXPECT_FALSE(map.layer_footprint_in_collision(1, beside));
  EXPECT_TRUE(map.footprint_in_collision(beside));
  EXPECT_FALSE(old.footprint_in_collision(beside));  // the old failure: checked against the mast only
  // The laser's own plane clears both marks again when the return moves on.
  map.update({views_laser_obs({Eigen::Vector3f(2.025f, 0.175f * 2.025f / 1.025f, 0.357f)})}, {}, seconds_to_ns(0.2));
  EXPECT_EQ(map.layer_cost_at(0, 1.025, 0.175), kCostFree);
  EXPECT_EQ(map.layer_cost_at(1, 1.025, 0.175), kCostFree);
}

// All observations clear before any marks: the camera's ray through a
// laser return of the same update leaves it.
TEST(LocalCostmapViews, AllRaysClearBeforeAnyMark) {
  LocalCostmap map;
  map.update({views_laser_obs({Eigen::Vector3f(1.525f, 0.025f, 0.357f)}),
              views_camera_obs({Eigen::Vector3f(3.0f, 0.025f, 0.20f)})},
             {}, 0);
  EXPECT_EQ(map.layer_cost_at(1, 1.525, 0.025), kCostLethal);
  EXPECT_EQ(map.layer_cost_at(0, 1.525, 0.025), kCostLethal);
}

TEST(LocalCostmapViews, WindowShiftsKeepTheMarkedHeights) {
  LocalCostmap map = views_map();
  map.update({views_camera_obs(views_face(2.5, 0.0, 0.0, 0.13, 0.2))}, {}, 0);
  map.update(std::vector<CostmapObservation>{}, {0.73, -0.41, 0.0}, 1);
  int ix = 0;
  int iy = 0;
  ASSERT_TRUE(map.world_to_cell(2.5, 0.0, &ix, &iy));
  EXPECT_EQ(map.layer_cost_at(0, 2.5, 0.0), kCostLethal);
  const std::pair<float, float> z = map.marked_heights_m(0, ix, iy);
  EXPECT_NEAR(z.first, 0.13f, 1e-5);
  EXPECT_NEAR(z.second, 0.20f, 1e-5);
}

}  // namespace
}  // namespace nav
