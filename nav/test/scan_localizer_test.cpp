#include "nav/scan_localizer.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <vector>

#include "config/load_error.h"

namespace nav {
namespace {

struct Segment {
  Eigen::Vector2d a, b;  // (m, world)
};

constexpr double kRangeMaxM = 8.0;

// A level LMS scan (181 beams over 180 degrees) of `walls` from the robot at
// `truth`, the scanner at the mount's t_s in base_link.
drivers::LaserScan scan_of(const std::vector<Segment>& walls, const drivers::Pose2D& truth) {
  drivers::LaserScan scan;
  scan.angle_min_rad = -drivers::kPi / 2;
  scan.angle_increment_rad = drivers::kPi / 180;
  scan.range_min_m = 0.05;
  scan.range_max_m = kRangeMaxM;
  const perception::LaserMount mount;
  const Eigen::Vector2d origin = drivers::apply(truth, mount.translation.head<2>());
  for (int i = 0; i < 181; ++i) {
    const Eigen::Vector2d d = drivers::heading(truth.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad);
    double best = kRangeMaxM;
    for (const Segment& w : walls) {
      // origin + t d = a + s (b - a)
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::fabs(den) < 1e-12) continue;
      const Eigen::Vector2d r = w.a - origin;
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
      const double s = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 0 && s >= 0 && s <= 1) best = std::min(best, t);
    }
    scan.ranges_m.push_back(static_cast<float>(best));
  }
  return scan;
}

// A box 0.8 x 0.6 m, 2 m ahead, and a wall beside: a scene that fixes x, y and yaw.
std::vector<Segment> box_and_wall() {
  const Eigen::Vector2d c(2.5, 0.2);
  const Eigen::Vector2d h(0.3, 0.4);
  return {{{c.x() - h.x(), c.y() - h.y()}, {c.x() - h.x(), c.y() + h.y()}},
          {{c.x() - h.x(), c.y() + h.y()}, {c.x() + h.x(), c.y() + h.y()}},
          {{c.x() + h.x(), c.y() + h.y()}, {c.x() + h.x(), c.y() - h.y()}},
          {{c.x() + h.x(), c.y() - h.y()}, {c.x() - h.x(), c.y() - h.y()}},
          {{-1.0, -1.5}, {5.0, -1.5}}};
}

double distance(const drivers::Pose2D& a, const drivers::Pose2D& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

TEST(ScanLocalizer, OdometryThatDriftedIsCorrectedBackToWhereTheScansPutTheRobot) {
  ScanLocalizer loc(ScanLocalizerConfig{}, perception::LaserMount{});
  const std::vector<Segment> scene = box_and_wall();
  (void)loc.add_scan(scan_of(scene, {0, 0, 0}), {0, 0, 0});  // draws the outline
  ASSERT_GT(loc.outline_points(), 20u);
  // The robot drives 1 m; odometry says it went 2 cm further and turned 0.015 rad.
  drivers::Pose2D truth{0, 0, 0}, odom{0, 0, 0};
  for (int k = 1; k <= 50; ++k) {
    truth = {0.02 * k, 0.0, 0.0};
    odom = {0.0204 * k, 0.0, 0.0003 * k};
    const ScanMatch m = loc.add_scan(scan_of(scene, truth), odom);
    ASSERT_TRUE(m.matched) << "scan " << k;
  }
  const drivers::Pose2D raw_error = drivers::relative(truth, odom);
  EXPECT_GT(std::hypot(raw_error.x_m, raw_error.y_m), 0.02);
  const drivers::Pose2D corrected = loc.corrected(odom);
  EXPECT_LT(distance(corrected, truth), 0.005);
  EXPECT_LT(std::fabs(drivers::angle_diff(corrected.yaw_rad, truth.yaw_rad)), 0.002);
}

TEST(ScanLocalizer, AlongTheOnlyWallInViewNothingIsCorrectedAndAcrossItIs) {
  ScanLocalizer loc(ScanLocalizerConfig{}, perception::LaserMount{});
  const std::vector<Segment> wall = {{{2.0, -6.0}, {2.0, 6.0}}};  // facing it: x is seen, y is not
  (void)loc.add_scan(scan_of(wall, {0, 0, 0}), {0, 0, 0});
  const drivers::Pose2D truth{0.3, 0.0, 0.0};
  const drivers::Pose2D odom{0.33, 0.02, 0.0};  // 3 cm too far toward the wall, 2 cm along it
  const ScanMatch m = loc.add_scan(scan_of(wall, truth), odom);
  ASSERT_TRUE(m.matched);
  const drivers::Pose2D corrected = loc.corrected(odom);
  EXPECT_NEAR(corrected.x_m, truth.x_m, 0.003);  // across the wall: corrected
  EXPECT_NEAR(corrected.y_m, odom.y_m, 0.003);    // along it: as odometry has it
}

TEST(ScanLocalizer, AScanThatDisagreesByMoreThanAStepIsNeitherBelievedNorDrawn) {
  ScanLocalizerConfig config;
  config.max_step_m = 0.02;
  ScanLocalizer loc(config, perception::LaserMount{});
  const std::vector<Segment> scene = box_and_wall();
  (void)loc.add_scan(scan_of(scene, {0, 0, 0}), {0, 0, 0});
  const std::size_t drawn = loc.outline_points();
  const ScanMatch m = loc.add_scan(scan_of(scene, {0, 0, 0}), {0.06, -0.03, 0.0});
  EXPECT_FALSE(m.matched);
  EXPECT_GE(m.pairs, config.min_pairs);
  EXPECT_EQ(m.added, 0u);
  EXPECT_EQ(loc.outline_points(), drawn);
  EXPECT_EQ(loc.correction().x_m, 0.0);
  EXPECT_EQ(loc.correction().y_m, 0.0);
}

TEST(ScanLocalizer, APitchedScanHitsTheFloorAndIsSkipped) {
  ScanLocalizer loc(ScanLocalizerConfig{}, perception::LaserMount{});
  drivers::LaserScan scan = scan_of(box_and_wall(), {0, 0, 0});
  scan.pitch_rad = -0.2;
  const ScanMatch m = loc.add_scan(scan, {0, 0, 0});
  EXPECT_EQ(m.added, 0u);
  EXPECT_EQ(loc.outline_points(), 0u);
}

TEST(ScanLocalizer, DisabledItLeavesOdometryAlone) {
  ScanLocalizerConfig config;
  config.enabled = false;
  ScanLocalizer loc(config, perception::LaserMount{});
  (void)loc.add_scan(scan_of(box_and_wall(), {0, 0, 0}), {0, 0, 0});
  (void)loc.add_scan(scan_of(box_and_wall(), {0, 0, 0}), {0.01, 0.0, 0.0});
  EXPECT_EQ(loc.outline_points(), 0u);
  const drivers::Pose2D p = loc.corrected({0.01, 0.0, 0.0});
  EXPECT_EQ(p.x_m, 0.01);
}

TEST(ScanLocalizer, ConfigIsReadAndCheckedWithTheFieldNamed) {
  const auto yaml = [](const std::string& text) {
    return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("stack.yaml"), "");
  };
  const ScanLocalizerConfig c = load_scan_localizer_config(yaml("{enabled: false, max_correspondence: 0.2, min_pairs: 12}"));
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.max_correspondence_m, 0.2);
  EXPECT_EQ(c.min_pairs, 12);
  EXPECT_THROW(load_scan_localizer_config(yaml("{max_correspondance: 0.2}")), config::LoadError);
  EXPECT_THROW(load_scan_localizer_config(yaml("{huber: -1}")), config::LoadError);
}

}  // namespace
}  // namespace nav
