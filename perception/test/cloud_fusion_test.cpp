// Algorithm 1 of the second paper (section 3.2) on frames, scans and clouds
// built in code: the filters, the laser's priority, the FIFO with ICP and the
// correspondence check.
#include "perception/cloud_fusion.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "test_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "config/load_error.h"

namespace perception {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

using test::Noise;

pcl::PointXYZRGB point(double x, double y, double z) {
  pcl::PointXYZRGB p;
  p.x = static_cast<float>(x), p.y = static_cast<float>(y), p.z = static_cast<float>(z);
  p.r = p.g = p.b = 128;
  return p;
}

FusionConfig no_sor() {
  FusionConfig c;
  c.sor_enabled = false;
  return c;
}

// A frame whose cloud holds `base_points` (given in base_link) as the left
// camera of `mount` sees them; an unorganized cloud when `width` is 0.
drivers::StereoFrame frame_of(const std::vector<Eigen::Vector3d>& base_points, const CameraMount& mount = {},
                              std::uint32_t width = 0) {
  drivers::StereoFrame f;
  f.width = width ? width : static_cast<std::uint32_t>(base_points.size());
  f.height = width ? static_cast<std::uint32_t>(base_points.size() / width) : 1;
  f.cloud.width = f.width;
  f.cloud.height = f.height;
  for (const auto& b : base_points) {
    const Eigen::Vector3d o = mount.optical_in_base.inverse() * b;
    f.cloud.points.push_back({static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z()), 10, 20, 30});
  }
  return f;
}

// A structured scene in a frame's base_link: a wall ahead, two boxes turned
// differently, a post and some floor, sampled at random (a regular lattice
// would let ICP lock one voxel grid onto the other).
std::vector<Eigen::Vector3d> scene(std::uint64_t seed) {
  Noise noise(seed);
  std::vector<Eigen::Vector3d> out;
  const auto face = [&](const Eigen::Vector3d& corner, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n) {
    for (int i = 0; i < n; ++i) {
      const double s = noise.uniform(), t = noise.uniform();  // in this order on every compiler
      out.push_back(corner + s * a + t * b);
    }
  };
  face({3.0, -1.5, 0.0}, {0, 3.0, 0}, {0, 0, 1.2}, 6000);  // the wall
  for (const auto& [centre, yaw] : {std::pair{Eigen::Vector2d(1.9, 0.5), 0.3}, std::pair{Eigen::Vector2d(2.2, -0.2), -0.5}}) {
    const Eigen::Vector3d u(std::cos(yaw), std::sin(yaw), 0), v(-std::sin(yaw), std::cos(yaw), 0), up(0, 0, 0.4);
    const Eigen::Vector3d c(centre.x(), centre.y(), 0.0);
    face(c - 0.2 * u - 0.2 * v, 0.4 * v, up, 800);  // the four sides of a 0.4 m box
    face(c + 0.2 * u - 0.2 * v, 0.4 * v, up, 800);
    face(c - 0.2 * u - 0.2 * v, 0.4 * u, up, 800);
    face(c - 0.2 * u + 0.2 * v, 0.4 * u, up, 800);
  }
  for (int i = 0; i < 1500; ++i) {  // a post of radius 5 cm
    const double a = noise.symmetric(std::numbers::pi);
    out.emplace_back(1.6 + 0.05 * std::cos(a), -0.9 + 0.05 * std::sin(a), noise.uniform());
  }
  face({1.0, -1.0, 0.0}, {1.8, 0, 0}, {0, 2.0, 0}, 4000);  // the floor
  return out;
}

Cloud to_cloud(const std::vector<Eigen::Vector3d>& points, const Eigen::Isometry3d& move = Eigen::Isometry3d::Identity()) {
  Cloud c;
  for (const auto& p : points) {
    const Eigen::Vector3d q = move * p;
    c.push_back(point(q.x(), q.y(), q.z()));
  }
  return c;
}

drivers::LaserScan fusion_scan(const std::vector<float>& ranges, double pitch_rad = 0.0) {
  drivers::LaserScan s;
  s.angle_min_rad = -0.1;
  s.angle_increment_rad = 0.1;
  s.range_min_m = 0.05;
  s.range_max_m = 8.0;
  s.pitch_rad = pitch_rad;
  s.ranges_m = ranges;
  return s;
}

Eigen::Isometry3d planar(double x, double y, double yaw) { return drivers::to_isometry({x, y, yaw}); }

TEST(CloudFusion, ThePioneerCameraMountIsTheUrdfLinkInOpticalAxes) {
  const Eigen::Isometry3d t = CameraMount{}.optical_in_base;
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(-0.01, 0.06, 0.522)));
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));   // z_opt = x_link
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));  // x_opt = -y_link
  EXPECT_TRUE((t.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));  // y_opt = -z_link
}

TEST(CloudFusion, StereoPointsWithoutDepthAreRemovedAndTheRestMovedToBaseLink) {
  drivers::StereoFrame f;
  f.width = 3;
  f.height = 2;
  f.cloud.width = 3;
  f.cloud.height = 2;
  f.cloud.points = {{0.0f, 0.0f, 1.0f, 1, 2, 3}, {kNan, kNan, kNan, 0, 0, 0}, {0.1f, -0.2f, 2.0f, 4, 5, 6},
                    {kNan, kNan, kNan, 0, 0, 0}, {-0.3f, 0.1f, 3.0f, 7, 8, 9}, {kNan, kNan, kNan, 0, 0, 0}};
  const CloudFusion fusion(no_sor(), CameraMount{}, LaserMount{});
  FusionStats stats;
  const Cloud::Ptr out = fusion.stereo_to_base(f, &stats);
  EXPECT_EQ(stats.stereo_pixels, 6u);
  EXPECT_EQ(stats.stereo_valid, 3u);
  ASSERT_EQ(out->size(), 3u);
  for (const auto& p : *out) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  // (0, 0, 1) in the optical frame is 1 m straight ahead of the camera.
  EXPECT_NEAR((*out)[0].x, -0.01 + 1.0, 1e-6);
  EXPECT_NEAR((*out)[0].y, 0.06, 1e-6);
  EXPECT_NEAR((*out)[0].z, 0.522, 1e-6);
  // x right, y down in the optical frame: (0.1, -0.2, 2) is right of and above the axis.
  EXPECT_NEAR((*out)[1].x, -0.01 + 2.0, 1e-6);
  EXPECT_NEAR((*out)[1].y, 0.06 - 0.1, 1e-6);
  EXPECT_NEAR((*out)[1].z, 0.522 + 0.2, 1e-6);
  EXPECT_EQ((*out)[2].r, 7);  // the camera's colour is kept
}

TEST(CloudFusion, StereoPointsTooNearOrTooFarFromTheCameraAreCut) {
  std::vector<Eigen::Vector3d> points;
  for (const double depth : {0.2, 0.39, 0.41, 1.0, 4.9, 5.1, 9.0}) points.push_back(Eigen::Vector3d(-0.01 + depth, 0.06, 0.522));
  const CloudFusion fusion(no_sor(), CameraMount{}, LaserMount{});
  FusionStats stats;
  const Cloud::Ptr out = fusion.stereo_to_base(frame_of(points), &stats);
  EXPECT_EQ(stats.stereo_valid, 7u);
  EXPECT_EQ(stats.stereo_in_range, 3u);
  ASSERT_EQ(out->size(), 3u);
  EXPECT_NEAR((*out)[0].x, -0.01 + 0.41, 1e-5);
  EXPECT_NEAR((*out)[2].x, -0.01 + 4.9, 1e-5);
}

TEST(CloudFusion, OutlierRemovalDropsSpecklesOfAnOrganizedFrame) {
  // A 40 x 30 frame of a wall 2 m ahead with a few pixels at a wrong depth.
  const CameraMount mount;
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) {
      const bool speckle = (u * 7 + v * 13) % 97 == 0;
      const double depth = speckle ? 1.2 : 2.0;
      const Eigen::Vector3d optical((u - 19.5) * 0.005 * depth, (v - 14.5) * 0.005 * depth, depth);
      points.push_back(mount.optical_in_base * optical);
    }
  }
  FusionConfig config;  // SOR on
  const CloudFusion fusion(config, mount, LaserMount{});
  FusionStats stats;
  const Cloud::Ptr out = fusion.stereo_to_base(frame_of(points, mount, 40), &stats);
  EXPECT_EQ(stats.stereo_in_range, 1200u);
  std::size_t speckles_left = 0;
  for (const auto& p : *out) speckles_left += p.x < 1.5f;
  EXPECT_EQ(speckles_left, 0u);
  EXPECT_GE(out->size(), 1200u - 13u - 40u);  // the 13 speckles and at most a few of the wall
  EXPECT_LT(out->size(), 1200u - 12u);
}

TEST(CloudFusion, TheSpeckleFilterDropsSmallPatchesOfDisparity) {
  // A far surface (4.5 m, 22 px of disparity, noise 0.3 px) with single
  // pixels 8 px off (1.2 m nearer; 4 px is the range): each a region of its own for
  // the speckle filter, which drops them before SOR (off here) runs.
  const CameraMount mount;
  std::vector<Eigen::Vector3d> points;
  std::vector<float> disparity;
  Noise noise(7);
  const double fb = 100.0;  // focal length times baseline (px m)
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) {
      const bool speckle = (u * 7 + v * 13) % 97 == 0;
      const double d = fb / 4.5 + noise.gaussian(0.3) + (speckle ? 8.0 : 0.0);
      const double depth = fb / d;
      disparity.push_back(static_cast<float>(d));
      points.push_back(mount.optical_in_base * Eigen::Vector3d((u - 19.5) * 0.005 * depth, (v - 14.5) * 0.005 * depth, depth));
    }
  }
  drivers::StereoFrame frame = frame_of(points, mount, 40);
  frame.disparity_px = disparity;
  const auto speckles_left = [&](const FusionConfig& config) {
    FusionStats stats;
    const Cloud::Ptr out = CloudFusion(config, mount, LaserMount{}).stereo_to_base(frame, &stats);
    std::size_t n = 0;
    for (const auto& p : *out) n += p.x < 4.2f;  // the surface's points lie beyond 4.2 m (5 sigma)
    return std::make_pair(n, out->size());
  };
  FusionConfig off;
  off.sor_enabled = false;
  off.speckle_size = 0;
  EXPECT_EQ(speckles_left(off).first, 13u);
  FusionConfig on = off;
  on.speckle_size = 100;  // stereo_image_proc's default
  const auto [left, kept] = speckles_left(on);
  EXPECT_EQ(left, 0u);
  EXPECT_GE(kept, 1200u - 13u - 40u);  // the surface stays
}

TEST(CloudFusion, LaserScansAreProjectedWithoutMaxRangeBeamsAndMovedByTheirOdometry) {
  const CloudFusion fusion(no_sor(), CameraMount{}, LaserMount{});
  // Beams at -0.1, 0, 0.1 rad; the middle one reads max range (no return).
  const std::vector<TimedScan> scans = {{fusion_scan({2.0f, 8.0f, 2.0f}), {0.0, 0.0, 0.0}},
                                        {fusion_scan({1.0f, 1.0f, 1.0f}), {0.1, 0.0, 0.0}}};
  FusionStats stats;
  // The frame is taken with the robot 0.2 m further on.
  const Cloud::Ptr out = fusion.laser_to_base(scans, {0.2, 0.0, 0.0}, &stats);
  EXPECT_EQ(stats.laser_points, 5u);
  ASSERT_EQ(out->size(), 5u);
  // Equation (3) at pitch 0: t_s + (d cos yaw, d sin yaw, 0), minus the shift.
  EXPECT_NEAR((*out)[0].x, 0.12 + 2.0 * std::cos(-0.1) - 0.2, 1e-5);
  EXPECT_NEAR((*out)[0].y, 2.0 * std::sin(-0.1), 1e-5);
  EXPECT_NEAR((*out)[0].z, 0.357, 1e-5);
  EXPECT_NEAR((*out)[3].x, 0.12 + 1.0 - 0.1, 1e-5);  // the second scan's middle beam
}

TEST(CloudFusion, StereoPointsNearLaserPointsGiveWayToTheLaser) {
  const CloudFusion fusion(no_sor(), CameraMount{}, LaserMount{});
  Cloud laser;
  laser.push_back(point(2.0, 0.0, 0.3));
  laser.push_back(point(2.0, 0.5, 0.3));
  Cloud stereo;
  stereo.push_back(point(2.03, 0.0, 0.3));   // 3 cm from a laser point: dropped
  stereo.push_back(point(2.0, 0.46, 0.32));  // 4.5 cm: dropped
  stereo.push_back(point(2.0, 0.0, 0.36));   // 6 cm: kept
  stereo.push_back(point(3.0, 0.0, 0.3));    // far from both: kept
  FusionStats stats;
  const Cloud::Ptr out = fusion.fuse(laser, stereo, &stats);
  ASSERT_EQ(out->size(), 4u);
  EXPECT_EQ(stats.stereo_fused, 2u);
  EXPECT_FLOAT_EQ((*out)[0].x, 2.0f);  // the laser's points first, then the stereo's kept
  EXPECT_FLOAT_EQ((*out)[2].z, 0.36f);
  EXPECT_FLOAT_EQ((*out)[3].x, 3.0f);
}

// A voxel both sensors hit (the past clouds' camera points were cleared only
// around their own scans) stands for the laser's hits: with one mean of
// all, it would carry neither colour and the laser's points would be lost to
// the detector and the costmap.
TEST(CloudFusion, DownsamplingKeepsTheLasersPointsWhereTheCameraSharesTheirVoxel) {
  FusionConfig c = no_sor();
  c.voxel_leaf_m = 0.5;  // the hit (2.16, -0.20, 0.36) well inside its voxel
  ASSERT_TRUE(c.voxel_laser_priority);  // the default
  const CloudFusion fusion(c, CameraMount{}, LaserMount{});
  c.voxel_laser_priority = false;
  const CloudFusion one_mean(c, CameraMount{}, LaserMount{});
  const Cloud::Ptr laser = fusion.laser_to_base({{fusion_scan({2.05f, 8.0f, 8.0f}), {0.0, 0.0, 0.0}}}, {0.0, 0.0, 0.0}, nullptr);
  ASSERT_EQ(laser->size(), 1u);
  const pcl::PointXYZRGB hit = (*laser)[0];
  Cloud both = *laser;
  both.push_back(point(hit.x + 0.01, hit.y + 0.01, hit.z + 0.01));  // the camera, in the laser's voxel
  both.push_back(point(hit.x + 0.02, hit.y - 0.01, hit.z));
  both.push_back(point(3.1, 1.1, 1.1));  // the camera alone
  both.push_back(point(3.12, 1.12, 1.1));
  const Cloud::Ptr mixed = one_mean.downsample(both);  // PCL's VoxelGrid
  ASSERT_EQ(mixed->size(), 2u);
  EXPECT_EQ(std::count_if(mixed->begin(), mixed->end(), is_laser_point), 0);  // the laser's hit is lost
  const Cloud::Ptr voxels = fusion.downsample(both);
  ASSERT_EQ(voxels->size(), 2u);
  ASSERT_TRUE(is_laser_point((*voxels)[0]));
  EXPECT_FLOAT_EQ((*voxels)[0].x, hit.x);  // the laser's own point, not a mean with the camera's
  EXPECT_FLOAT_EQ((*voxels)[0].z, hit.z);
  EXPECT_FALSE(is_laser_point((*voxels)[1]));
  EXPECT_FLOAT_EQ((*voxels)[1].x, 3.11f);  // camera-only voxels keep the mean point
  EXPECT_FLOAT_EQ((*voxels)[1].y, 1.11f);
  // A non-finite point is no voxel (and no crash).
  both.push_back(point(kNan, 0.0, 0.0));
  EXPECT_EQ(fusion.downsample(both)->size(), 2u);
}

TEST(CloudFusion, IcpRealignsAPastCloudFromAnOdometryGuessWithAnErrorAndAcceptsIt) {
  const CloudFusion fusion(no_sor(), CameraMount{}, LaserMount{});
  const std::vector<Eigen::Vector3d> world = scene(1);
  // The robot moved by `truth` between the past cloud and the current one:
  // a point p of the current base frame was truth * p in the past one.
  const Eigen::Isometry3d truth = planar(0.15, 0.05, 0.06);
  const Cloud current = to_cloud(world);
  const Cloud past = to_cloud(world, truth);
  // Odometry's guess of where the past cloud lies in the current frame is off
  // by 8 cm and 2 degrees.
  const Eigen::Isometry3d guess = truth.inverse() * planar(0.06, -0.05, 0.035);
  const RegistrationTarget target = fusion.prepare_target(fusion.downsample(current));
  const Registration r = fusion.register_past(*fusion.downsample(past), guess, target);
  EXPECT_TRUE(r.icp_run);
  EXPECT_TRUE(r.icp_converged);
  const Eigen::Isometry3d error = truth * r.past_in_current;  // identity when exact
  EXPECT_LT(error.translation().norm(), 0.005);
  EXPECT_LT(std::fabs(Eigen::AngleAxisd(error.linear()).angle()), 0.003);
  EXPECT_TRUE(r.accepted);
  EXPECT_GT(r.correspondence_fraction, 0.95);
  // Without ICP the same guess leaves the clouds apart (the floor's voxels
  // match under any shift along it, so the fraction stays above half).
  FusionConfig off = no_sor();
  off.icp_max_iterations = 0;
  const CloudFusion odometry_only(off, CameraMount{}, LaserMount{});
  const Registration unaligned = odometry_only.register_past(*fusion.downsample(past), guess, target);
  EXPECT_FALSE(unaligned.icp_run);
  EXPECT_LT(unaligned.correspondence_fraction, 0.8);
}

TEST(CloudFusion, APastCloudOfAnotherSceneFailsTheCorrespondenceCheck) {
  const CloudFusion fusion(no_sor(), CameraMount{}, LaserMount{});
  const Cloud current = to_cloud(scene(2));
  Noise noise(3);
  Cloud unrelated;  // scattered points where the current cloud has nothing
  for (int i = 0; i < 3000; ++i) {
    const double x = noise.symmetric(2.5) - 2.0, y = noise.symmetric(2.0), z = 0.1 + noise.uniform();
    unrelated.push_back(point(x, y, z));
  }
  const RegistrationTarget target = fusion.prepare_target(fusion.downsample(current));
  testing::internal::CaptureStderr();
  const Registration r = fusion.register_past(*fusion.downsample(unrelated), Eigen::Isometry3d::Identity(), target);
  // Hardly a point of it within ICP's reach of the current structure: PCL's
  // ICP would stop at once, unconverged, printing "Not enough
  // correspondences found"; register_past takes that outcome without the call.
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(r.icp_run);
  EXPECT_FALSE(r.icp_converged);
  EXPECT_LT(r.correspondence_fraction, 0.1);
  EXPECT_FALSE(r.accepted);
}

void accumulates_the_last_k_aligned_clouds(bool icp_every_past) {
  FusionConfig config = no_sor();
  config.k = 3;
  config.icp_every_past = icp_every_past;
  CloudFusion fusion(config, CameraMount{}, LaserMount{});
  const std::vector<Eigen::Vector3d> world = scene(4);
  // Three frames of the same scene while the robot drives 0.1 m per frame
  // along x; odometry reads 5% short.
  std::size_t single = 0;
  for (int t = 0; t < 3; ++t) {
    const Eigen::Isometry3d robot = planar(0.1 * t, 0.0, 0.0);
    const Cloud& out = fusion.cycle(frame_of([&] {
                                      std::vector<Eigen::Vector3d> seen;
                                      for (const auto& p : world) seen.push_back(robot.inverse() * p);
                                      return seen;
                                    }()),
                                    {}, {0.095 * t, 0.0, 0.0});
    if (t == 0) single = out.size();
    EXPECT_EQ(fusion.stats().past_accepted, static_cast<std::size_t>(t)) << "frame " << t;
    EXPECT_EQ(fusion.stats().past_rejected, 0u);
  }
  EXPECT_EQ(fusion.stored_clouds(), 2u);                 // k - 1
  EXPECT_GE(fusion.stats().output, 3 * single - 3 * 40);  // three clouds (the cut trims a few at the edge)
  // The accumulated wall stays one wall: ICP removed the odometry's 1 cm error.
  double lo = 1e9, hi = -1e9;
  for (const auto& p : fusion.cycle(frame_of([&] {
                                      std::vector<Eigen::Vector3d> seen;
                                      for (const auto& p : world) seen.push_back(planar(0.3, 0.0, 0.0).inverse() * p);
                                      return seen;
                                    }()),
                                    {}, {0.285, 0.0, 0.0})) {
    if (p.z > 0.5f && std::fabs(p.y) < 1.0f && p.x > 2.0f) {
      lo = std::min(lo, static_cast<double>(p.x));
      hi = std::max(hi, static_cast<double>(p.x));
    }
  }
  EXPECT_LT(hi - lo, 0.006 + 0.006);  // the wall's own +-3 mm, twice
  // Every past cloud was moved off its odometry guess (by ~4-6 mm here):
  // by its own ICP, or by the newest one's correction.
  ASSERT_EQ(fusion.stats().icp_corrections_m.size(), 2u);
  for (double c : fusion.stats().icp_corrections_m) EXPECT_GT(c, 0.002);
  // Then a frame of something else entirely: the past clouds stay out.
  Noise noise(5);
  std::vector<Eigen::Vector3d> other;
  for (int i = 0; i < 4000; ++i) {
    const double x = 1.0 + noise.uniform() * 0.5, y = noise.symmetric(0.2), z = 0.6 + noise.symmetric(0.1);
    other.emplace_back(x, y, z);
  }
  const Cloud& out = fusion.cycle(frame_of(other), {}, {0.38, 0.0, 0.0});
  EXPECT_EQ(fusion.stats().past_accepted, 0u);
  EXPECT_EQ(fusion.stats().past_rejected, 2u);
  EXPECT_EQ(out.size(), fusion.stats().fused);
}

TEST(CloudFusion, CycleAccumulatesTheLastKAlignedCloudsAndSkipsUnrelatedOnes) { accumulates_the_last_k_aligned_clouds(true); }

// The paper's line 16: one ICP for T_t^{t-1}, its correction moving all of V.
TEST(CloudFusion, OneRegistrationACycleMovesTheOlderCloudsWithTheNewest) { accumulates_the_last_k_aligned_clouds(false); }

TEST(CloudFusion, TheSameInputsGiveTheSameCloud) {
  const std::vector<Eigen::Vector3d> world = scene(6);
  std::vector<Cloud> outputs;
  for (int run = 0; run < 2; ++run) {
    CloudFusion fusion(FusionConfig{}, CameraMount{}, LaserMount{});
    Cloud last;
    for (int t = 0; t < 4; ++t) {
      std::vector<Eigen::Vector3d> seen;
      for (const auto& p : world) seen.push_back(planar(0.05 * t, 0.0, 0.01 * t).inverse() * p);
      last = fusion.cycle(frame_of(seen), {{fusion_scan({2.0f, 2.5f, 3.0f}, 0.1), {0.05 * t, 0.0, 0.01 * t}}},
                          {0.05 * t, 0.0, 0.01 * t});
    }
    outputs.push_back(last);
  }
  ASSERT_EQ(outputs[0].size(), outputs[1].size());
  for (std::size_t i = 0; i < outputs[0].size(); ++i) {
    ASSERT_EQ(outputs[0][i].x, outputs[1][i].x);
    ASSERT_EQ(outputs[0][i].y, outputs[1][i].y);
    ASSERT_EQ(outputs[0][i].z, outputs[1][i].z);
  }
}

config::YamlNode fusion_yaml(const std::string& text) {
  return config::YamlNode(YAML::Load(text), std::make_shared<const std::string>("fusion.yaml"), "fusion");
}

TEST(CloudFusion, ConfigLoadsKnownFieldsAndRejectsUnknownOnesAndBadRanges) {
  const FusionConfig c = load_fusion_config(fusion_yaml("{k: 3, voxel_leaf: 0.05, sor_enabled: false, near_cut: 0.5, "
                                                 "icp_max_iterations: 10, min_correspondence_fraction: 0.7}"));
  EXPECT_EQ(c.k, 3);
  EXPECT_DOUBLE_EQ(c.voxel_leaf_m, 0.05);
  EXPECT_FALSE(c.sor_enabled);
  EXPECT_DOUBLE_EQ(c.near_cut_m, 0.5);
  EXPECT_DOUBLE_EQ(c.far_cut_m, FusionConfig{}.far_cut_m);  // the defaults stay
  EXPECT_EQ(c.icp_max_iterations, 10);
  EXPECT_DOUBLE_EQ(c.min_correspondence_fraction, 0.7);
  const FusionConfig defaults = load_fusion_config(fusion_yaml("{}"));
  EXPECT_EQ(defaults.k, 5);
  EXPECT_EQ(defaults.sor_mean_k, 20);
  EXPECT_THROW(load_fusion_config(fusion_yaml("{kk: 3}")), config::LoadError);
  EXPECT_THROW(load_fusion_config(fusion_yaml("{k: 0}")), config::LoadError);
  EXPECT_THROW(load_fusion_config(fusion_yaml("{min_correspondence_fraction: 1.5}")), config::LoadError);
  EXPECT_THROW(load_fusion_config(fusion_yaml("{near_cut: 2.0, far_cut: 1.0}")), config::LoadError);
  try {
    load_fusion_config(fusion_yaml("{voxel_leaf: -1}"));
    FAIL();
  } catch (const config::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_leaf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace perception
