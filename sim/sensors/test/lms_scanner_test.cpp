// The nodding LMS against analytic scenes (first paper, sections 2-3).
#include "sim/lms_scanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "testing/sensor_scenes.h"
#include "sim/ray_caster.h"
#include "sim/world.h"

namespace sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

LmsConfig held_at(double pitch_deg, bool noise) {
  LmsConfig c;
  c.servo.pitch_min_rad = c.servo.pitch_max_rad = pitch_deg * kDeg;
  c.servo.rate_rad_per_scan = 0.0;
  c.servo.encoder_resolution_rad = 0.0;
  if (!noise) c.range_sigma_m = 0.0;
  return c;
}

// Steps the world and collects `n` scans.
std::vector<drivers::LaserScan> scans(World* world, LmsScanner* lms, int n) {
  RayCaster caster(*world, {world->robot_body_name()});
  std::vector<drivers::LaserScan> out;
  lms->update(*world, caster);
  while (static_cast<int>(out.size()) < n) {
    world->step();
    caster.sync(*world);
    lms->update(*world, caster);
    drivers::LaserScan s;
    while (lms->next_scan(&s)) out.push_back(s);
  }
  out.resize(static_cast<std::size_t>(n));
  return out;
}

// Equation (3): the beam's point in the base frame from range, yaw and pitch.
Eigen::Vector3d equation3(double d, double yaw, double pitch, const Eigen::Vector3d& t_s) {
  const Eigen::Matrix3d r_y = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return r_y * Eigen::Vector3d(d * std::cos(yaw), d * std::sin(yaw), 0.0) + t_s;
}

const Eigen::Vector3d kLaserInBase(0.12, 0.0, 0.357);  // t_s of the Pioneer's URDF
constexpr int kCentre = 90;                            // beam straight ahead in the 1-degree mode

TEST(Lms, ModesHaveTheirBeamCountsAndScanTimes) {
  LmsConfig c;
  EXPECT_EQ(c.beams(), 181);
  EXPECT_EQ(c.scan_period_ns(), 13'320'000);
  EXPECT_EQ(c.beam_time_ns(180), 180 * 37'000);  // the mirror sweeps 180 deg in half a turn
  c.angular_resolution_deg = 0.5;
  EXPECT_EQ(c.beams(), 361);
  EXPECT_EQ(c.scan_period_ns(), 26'640'000);
  EXPECT_EQ(c.beam_time_ns(1), 13'320'000 + 0);  // odd beams come on the second turn
  c.angular_resolution_deg = 0.25;
  EXPECT_EQ(c.beams(), 721);
  EXPECT_EQ(c.scan_period_ns(), 53'280'000);
}

TEST(Lms, RangeToAPlaneIsWithinTheNoiseAndScansAreOnTheirPeriod) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {3.05, 0, 1}, {0.1, 6, 2}, "grey");
  const RobotModel robot = test::pioneer();
  World world(w, &robot, {});
  LmsScanner lms(held_at(0.0, true), world, RandomStream(1));
  const auto got = scans(&world, &lms, 200);
  const double truth = 3.0 - kLaserInBase.x();
  double sum = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].stamp_ns, static_cast<drivers::TimeNs>(k) * 13'320'000);
    const double r = got[k].ranges_m[kCentre];
    EXPECT_NEAR(r, truth, 5 * 0.01);
    sum += r;
  }
  EXPECT_NEAR(sum / static_cast<double>(got.size()), truth, 3 * 0.01 / std::sqrt(200.0) + 0.0005);
  // Without noise, exact to the 1 mm resolution.
  World quiet(w, &robot, {});
  LmsScanner exact(held_at(0.0, false), quiet, RandomStream(1));
  EXPECT_NEAR(scans(&quiet, &exact, 1)[0].ranges_m[kCentre], truth, 0.0006);
}

TEST(Lms, Equation3PutsEveryBeamOnTheSurfaceItHit) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "wall", {2.05, 0, 1}, {0.1, 8, 2}, "grey");
  const RobotModel robot = test::pioneer();
  for (const double pitch_deg : {-15.0, 0.0, 10.0, 25.0}) {
    World world(w, &robot, {});
    LmsScanner lms(held_at(pitch_deg, false), world, RandomStream(2));
    const drivers::LaserScan s = scans(&world, &lms, 1)[0];
    EXPECT_NEAR(s.pitch_rad, pitch_deg * kDeg, 1e-12);
    int on_wall = 0, on_floor = 0;
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
      if (s.ranges_m[i] >= s.range_max_m) continue;
      const Eigen::Vector3d p = equation3(s.ranges_m[i], s.angle_min_rad + static_cast<double>(i) * s.angle_increment_rad, s.pitch_rad, kLaserInBase);
      const bool wall = std::fabs(p.x() - 2.0) < 0.002, floor = std::fabs(p.z()) < 0.002;
      EXPECT_TRUE(wall || floor) << "pitch " << pitch_deg << " beam " << i << " at " << p.transpose();
      on_wall += wall;
      on_floor += floor;
    }
    EXPECT_GT(on_wall + on_floor, 100);
    if (pitch_deg >= 10.0) {
      EXPECT_GT(on_floor, 0);
    }
  }
}

TEST(Lms, ACanOnTheFloorIsMissedHorizontallyAndHitPitchedDown) {
  WorldModel w = test::empty_room();
  test::add_cylinder(&w, "can", {1.5, 0, 0.06}, 0.033, 0.12, "grey");
  const RobotModel robot = test::pioneer();
  const double to_can = 1.5 - 0.033 - kLaserInBase.x();
  for (const double pitch_deg : {0.0, 12.0}) {
    World world(w, &robot, {});
    LmsScanner lms(held_at(pitch_deg, false), world, RandomStream(3));
    const float r = scans(&world, &lms, 1)[0].ranges_m[kCentre];
    if (pitch_deg == 0.0) {
      EXPECT_FLOAT_EQ(r, 8.0f);  // nothing returns: the max-range reading
    } else {
      EXPECT_NEAR(r * std::cos(pitch_deg * kDeg), to_can, 0.003);
    }
  }
}

TEST(Lms, BlackSurfacesDropReturnsAtTheModelsRate) {
  WorldModel w = test::empty_room();
  test::add_box(&w, "black_wall", {2.05, 0, 1}, {0.1, 6, 2}, "black");
  const RobotModel robot = test::pioneer();
  World world(w, &robot, {});
  const LmsConfig config = held_at(0.0, false);
  LmsScanner lms(config, world, RandomStream(4));
  const double p = lms_return_probability(config, w.materials.at("black"), 1.0);
  EXPECT_NEAR(p, (0.03 - 0.02) / (0.10 - 0.02), 1e-12);
  int returns = 0, beams = 0;
  for (const auto& s : scans(&world, &lms, 300)) {
    for (int i = kCentre - 10; i <= kCentre + 10; ++i) {  // near-normal incidence
      ++beams;
      returns += s.ranges_m[static_cast<std::size_t>(i)] < 8.0f;
    }
  }
  const double rate = static_cast<double>(returns) / beams;
  EXPECT_NEAR(rate, p, 4 * std::sqrt(p * (1 - p) / beams));
  EXPECT_LT(rate, 0.2);
}

TEST(Lms, RoundMetalLegsReturnOnlyNearNormalIncidence) {
  WorldModel w = test::empty_room();
  test::add_cylinder(&w, "leg", {1.0, 0, 0.36}, 0.02, 0.72, "chrome");
  const RobotModel robot = test::pioneer();
  const LmsConfig config = held_at(0.0, false);
  // Where the beams hit the leg and at what incidence, without dropouts.
  World probe_world(w, &robot, {});
  RayCaster caster(probe_world, {probe_world.robot_body_name()});
  const Eigen::Vector3d origin = kLaserInBase;
  double expected = 0;
  std::vector<int> leg_beams;
  for (int i = 0; i < config.beams(); ++i) {
    const double yaw = (i - kCentre) * kDeg;
    const Eigen::Vector3f dir(static_cast<float>(std::cos(yaw)), static_cast<float>(std::sin(yaw)), 0.0f);
    const RayHit h = caster.cast({origin.cast<float>(), dir, 8.0f});
    if (!h.hit() || h.material->name != "chrome") continue;
    leg_beams.push_back(i);
    expected += lms_return_probability(config, *h.material, -h.normal.dot(dir));
  }
  ASSERT_GE(leg_beams.size(), 2u);  // 4 cm at 0.88 m: about 2.6 beams of 1 degree
  expected /= static_cast<double>(leg_beams.size());
  World world(w, &robot, {});
  LmsScanner lms(config, world, RandomStream(5));
  int returns = 0, total = 0;
  for (const auto& s : scans(&world, &lms, 400)) {
    for (int i : leg_beams) {
      ++total;
      returns += s.ranges_m[static_cast<std::size_t>(i)] < 8.0f;
    }
  }
  const double rate = static_cast<double>(returns) / total;
  EXPECT_NEAR(rate, expected, 4 * std::sqrt(expected * (1 - expected) / total) + 1e-9);
  EXPECT_LT(rate, 0.9);  // a grey leg of the same shape would return every beam
}

TEST(Lms, TheServoNodsBetweenItsBoundsAtTheCommandedRate) {
  ServoConfig c;
  c.pitch_min_rad = -10 * kDeg;
  c.pitch_max_rad = 30 * kDeg;
  c.rate_rad_per_scan = 2 * kDeg;
  c.encoder_resolution_rad = 0;
  NoddingServo servo(c);
  double lo = 1e9, hi = -1e9;
  for (int k = 1; k <= 100; ++k) {
    servo.advance_to(k * 13'320'000LL);
    lo = std::min(lo, servo.pitch_rad());
    hi = std::max(hi, servo.pitch_rad());
  }
  EXPECT_NEAR(lo, -10 * kDeg, 1e-9);
  EXPECT_NEAR(hi, 30 * kDeg, 1e-9);
  servo.advance_to(0);  // never backward
  // 20 scans from the lower bound: 40 degrees up -> at the upper bound.
  NoddingServo fresh(c);
  fresh.advance_to(20 * 13'320'000LL);
  EXPECT_NEAR(fresh.pitch_rad(), 30 * kDeg, 1e-9);
  fresh.advance_to(25 * 13'320'000LL);
  EXPECT_NEAR(fresh.pitch_rad(), 20 * kDeg, 1e-9);  // and back down 5 scans' worth
  drivers::ServoCommand narrow;
  narrow.pitch_min_rad = 0;
  narrow.pitch_max_rad = 5 * kDeg;
  narrow.rate_rad_per_scan = 1 * kDeg;
  fresh.command(narrow);
  fresh.advance_to(100 * 13'320'000LL);
  EXPECT_GE(fresh.pitch_rad(), -1e-12);
  EXPECT_LE(fresh.pitch_rad(), 5 * kDeg + 1e-12);
}

}  // namespace
}  // namespace sim
