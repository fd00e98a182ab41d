// GCC 12 reports Eigen's unaligned 16-byte SSE load of a Vector3f inside
// Eigen::umeyama (instantiated here by PCL's ICP through
// TransformationEstimationSVD) as -Warray-bounds: a false positive of the
// middle end that the system-header exemption does not cover, since it is
// reported in xmmintrin.h after inlining. It must be silenced before the first
// include pulls in xmmintrin.h.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "perception/cloud_fusion.h"

#include <pcl/common/transforms.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <algorithm>
#include <optional>
#include <cmath>
#include <limits>
#include <cstdint>
#include <utility>

#include "neighbour_search.h"
#include "speckle_filter.h"

namespace perception {
namespace {

// A non-owning ConstPtr for PCL's setInputCloud: the caller's cloud outlives
// the filter, and copying ~10^5 points only to wrap them would cost more
// than some of the filters.
Cloud::ConstPtr borrow(const Cloud& cloud) { return Cloud::ConstPtr(&cloud, [](const Cloud*) {}); }

// The laser measures geometry, not colour; its points get one colour so that
// a viewer tells them from the camera's.
constexpr std::uint8_t kLaserR = 255, kLaserG = 96, kLaserB = 0;

}  // namespace

bool is_laser_point(const pcl::PointXYZRGB& p) { return p.r == kLaserR && p.g == kLaserG && p.b == kLaserB; }

Eigen::Isometry3d pioneer_stereo_left_optical_in_base() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // Columns: the optical axes in base_link (x_opt = -y, y_opt = -z, z_opt = x).
  t.linear() << 0, 0, 1,  //
      -1, 0, 0,           //
      0, -1, 0;
  t.translation() = Eigen::Vector3d(-0.01, 0.06, 0.522);
  return t;
}

FusionConfig load_fusion_config(const config::YamlNode& n) {
  n.allow_only({"k", "voxel_leaf", "voxel_laser_priority", "speckle_size", "speckle_range", "sor_enabled", "sor_mean_k", "sor_stddev", "near_cut", "far_cut",
                "laser_priority_radius", "icp_max_iterations", "icp_step_tolerance", "icp_max_correspondence", "icp_planar", "icp_min_height",
                "icp_min_points", "icp_max_points", "icp_every_past", "correspondence_distance",
                "min_correspondence_fraction"});
  FusionConfig c;
  if (const auto v = n.optional("k")) c.k = static_cast<int>(v->integer(1, 100));
  c.voxel_leaf_m = n.number_or("voxel_leaf", c.voxel_leaf_m, 0.005, 1.0, "m");
  c.voxel_laser_priority = n.boolean_or("voxel_laser_priority", c.voxel_laser_priority);
  if (const auto v = n.optional("speckle_size")) c.speckle_size = static_cast<int>(v->integer(0, 1000000));
  c.speckle_range_px = n.number_or("speckle_range", c.speckle_range_px, 0.0, 1000.0, "px");
  c.sor_enabled = n.boolean_or("sor_enabled", c.sor_enabled);
  if (const auto v = n.optional("sor_mean_k")) c.sor_mean_k = static_cast<int>(v->integer(1, 1000));
  c.sor_stddev = n.number_or("sor_stddev", c.sor_stddev, 0.0, 100.0, "");
  c.near_cut_m = n.number_or("near_cut", c.near_cut_m, 0.0, 100.0, "m");
  c.far_cut_m = n.number_or("far_cut", c.far_cut_m, 0.0, 1000.0, "m");
  if (c.far_cut_m <= c.near_cut_m) n["far_cut"].fail("a value larger than near_cut (" + std::to_string(c.near_cut_m) + " m)");
  c.laser_priority_radius_m = n.number_or("laser_priority_radius", c.laser_priority_radius_m, 0.0, 1.0, "m");
  if (const auto v = n.optional("icp_max_iterations")) c.icp_max_iterations = static_cast<int>(v->integer(0, 1000));
  c.icp_step_tolerance_m = n.number_or("icp_step_tolerance", c.icp_step_tolerance_m, 1e-6, 0.1, "m");
  c.icp_max_correspondence_m = n.number_or("icp_max_correspondence", c.icp_max_correspondence_m, 0.001, 10.0, "m");
  c.icp_planar = n.boolean_or("icp_planar", c.icp_planar);
  c.icp_every_past = n.boolean_or("icp_every_past", c.icp_every_past);
  c.icp_min_height_m = n.number_or("icp_min_height", c.icp_min_height_m, -10.0, 10.0, "m");
  if (const auto v = n.optional("icp_min_points")) c.icp_min_points = static_cast<int>(v->integer(3, 1000000));
  if (const auto v = n.optional("icp_max_points")) c.icp_max_points = static_cast<int>(v->integer(3, 10000000));
  c.correspondence_distance_m = n.number_or("correspondence_distance", c.correspondence_distance_m, 0.001, 10.0, "m");
  c.min_correspondence_fraction = n.number_or("min_correspondence_fraction", c.min_correspondence_fraction, 0.0, 1.0, "");
  return c;
}

// --- RegistrationTarget -------------------------------------------------------

struct RegistrationTarget::Impl {
  Cloud::ConstPtr voxels;
  Cloud::Ptr structure;
  std::shared_ptr<detail::RadiusGrid> voxel_grid;      // correspondence check
  std::shared_ptr<detail::GridSearch> structure_grid;  // ICP's correspondences
};

RegistrationTarget::RegistrationTarget(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RegistrationTarget::~RegistrationTarget() = default;
RegistrationTarget::RegistrationTarget(RegistrationTarget&&) noexcept = default;
RegistrationTarget& RegistrationTarget::operator=(RegistrationTarget&&) noexcept = default;
const Cloud& RegistrationTarget::voxels() const { return *impl_->voxels; }
const Cloud& RegistrationTarget::structure() const { return *impl_->structure; }

// --- CloudFusion --------------------------------------------------------------

CloudFusion::CloudFusion(const FusionConfig& config, const CameraMount& camera, const LaserMount& laser)
    : config_(config), camera_(camera), laser_(laser) {}

CloudFusion::~CloudFusion() = default;

void CloudFusion::reset() {
  fifo_.clear();
  output_.clear();
  stats_ = FusionStats{};
}

Cloud::Ptr CloudFusion::stereo_to_base(const drivers::StereoFrame& frame, FusionStats* stats) const {
  // The frame's organized cloud as PCL's, in the optical frame. The filters
  // below pass indices into it, so that it stays organized for SOR's
  // neighbour search and nothing is copied until the end.
  Cloud::Ptr raw(new Cloud);
  raw->resize(frame.cloud.points.size());
  raw->width = frame.cloud.width;
  raw->height = frame.cloud.height;
  const bool organized = static_cast<std::size_t>(raw->width) * raw->height == raw->size() && raw->height > 1;
  if (!organized) {
    raw->width = static_cast<std::uint32_t>(raw->size());
    raw->height = 1;
  }
  raw->is_dense = false;
  for (std::size_t i = 0; i < frame.cloud.points.size(); ++i) {
    const drivers::PointXYZRGB& s = frame.cloud.points[i];
    pcl::PointXYZRGB& d = (*raw)[i];
    d.x = s.x, d.y = s.y, d.z = s.z;
    d.r = s.r, d.g = s.g, d.b = s.b;
  }

  // Before Algorithm 1: the matcher's speckles (speckle_filter.h), as the
  // paper's stereo_image_proc removed them before any point was made.
  if (organized) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const std::size_t i : detail::speckle_pixels(frame.disparity_px, raw->width, raw->height, config_.speckle_size,
                                                      config_.speckle_range_px)) {
      (*raw)[i].x = (*raw)[i].y = (*raw)[i].z = nan;
    }
  }

  // Algorithm 1, line 4: pixels without depth.
  pcl::IndicesPtr valid(new pcl::Indices);
  pcl::removeNaNFromPointCloud(*raw, *valid);

  // Line 8: points too close to the camera are the noisiest (depth error
  // grows as z^2 / (f b)), and beyond far_cut they are worse still. The
  // rigid move to base_link commutes with the filters, so they run in the
  // optical frame, where "distance to the camera" is the field z.
  pcl::IndicesPtr in_range(new pcl::Indices);
  pcl::PassThrough<pcl::PointXYZRGB> pass;
  pass.setInputCloud(raw);
  pass.setIndices(valid);
  pass.setFilterFieldName("z");
  pass.setFilterLimits(static_cast<float>(config_.near_cut_m), static_cast<float>(config_.far_cut_m));
  pass.filter(*in_range);

  // Lines 5-6: isolated points (speckles, matching failures): SOR over the
  // in-range points, every valid point a possible neighbour, so the paper's
  // order (SOR, then the cut) but for SOR's statistics, which are taken over
  // the kept points only. On an organized frame the k-NN come from the image
  // (detail::organized_statistical_outlier_removal: PCL's SOR with its
  // kd-tree costs about 300 ms per 320 x 240 frame here); otherwise PCL's.
  pcl::IndicesPtr kept = in_range;
  if (config_.sor_enabled && in_range->size() > static_cast<std::size_t>(config_.sor_mean_k)) {
    kept.reset(new pcl::Indices);
    if (organized) {
      *kept = detail::organized_statistical_outlier_removal(*raw, *in_range, config_.sor_mean_k, config_.sor_stddev);
    } else {
      pcl::StatisticalOutlierRemoval<pcl::PointXYZRGB> sor;
      sor.setInputCloud(raw);
      sor.setIndices(in_range);
      sor.setMeanK(config_.sor_mean_k);
      sor.setStddevMulThresh(config_.sor_stddev);
      sor.filter(*kept);
    }
  }

  // Line 3: to the robot frame with the calibrated extrinsics (section 3.1).
  Cloud::Ptr base(new Cloud);
  pcl::transformPointCloud(*raw, *kept, *base, camera_.optical_in_base.matrix().cast<float>());
  if (stats) {
    stats->stereo_pixels = raw->size();
    stats->stereo_valid = valid->size();
    stats->stereo_in_range = in_range->size();
    stats->stereo_filtered = kept->size();
  }
  return base;
}

Cloud::Ptr CloudFusion::laser_to_base(const std::vector<TimedScan>& scans, const drivers::Pose2D& odom_at_frame,
                                      FusionStats* stats) const {
  // Section 3.2: the laser and the camera run at different rates; each scan
  // is moved by the odometry shift between its time and the frame's (the
  // software synchronization), so P_L is in base_link at the frame's time.
  Cloud::Ptr out(new Cloud);
  const Eigen::Isometry3d odom_to_current = drivers::to_isometry(odom_at_frame).inverse();
  for (const TimedScan& s : scans) {
    const Eigen::Isometry3d shift = odom_to_current * drivers::to_isometry(s.odom);
    for (const ScanPoint& q : project_scan(s.scan, laser_)) {  // equation (3) of the first paper
      if (q.max_range) continue;                                // no return: nothing is there
      const Eigen::Vector3d p = shift * q.p;
      pcl::PointXYZRGB point;
      point.x = static_cast<float>(p.x()), point.y = static_cast<float>(p.y()), point.z = static_cast<float>(p.z());
      point.r = kLaserR, point.g = kLaserG, point.b = kLaserB;
      out->push_back(point);
    }
  }
  if (stats) stats->laser_points = out->size();
  return out;
}

Cloud::Ptr CloudFusion::fuse(const Cloud& laser, const Cloud& stereo, FusionStats* stats) const {
  // Line 9, "with priority to laser scan due to the higher accuracy of the
  // sensor": where both see a surface, the laser's points stand for it.
  Cloud::Ptr out(new Cloud(laser));
  out->reserve(laser.size() + stereo.size());
  const auto r = static_cast<float>(config_.laser_priority_radius_m);
  if (r > 0.0f && !laser.empty() && !stereo.empty()) {
    const detail::RadiusGrid near_laser(laser, config_.laser_priority_radius_m);
    for (const auto& p : stereo) {
      if (!near_laser.any_within(p.x, p.y, p.z, r)) out->push_back(p);
    }
  } else {
    *out += stereo;
  }
  if (stats) {
    stats->stereo_fused = out->size() - laser.size();
    stats->fused = out->size();
  }
  return out;
}

Cloud::Ptr CloudFusion::downsample(const Cloud& cloud) const {
  // Section 3.2: "a regular spatial discretization ... keeping the mean point
  // for each occupied voxel" before ICP: fewer points, evenly spread. With
  // voxel_laser_priority a voxel the laser hit keeps the mean of the laser's
  // points only (line 9's priority, at the voxel): a mean of both would
  // carry neither sensor's colour, and the detector and the costmap, which
  // tell the sensors apart by it, would lose the laser's hits wherever
  // camera points lie beside them (the past k - 1 clouds' camera points were
  // cleared only around their own scans, the first frame's not at all). PCL's
  // VoxelGrid cannot do that; the hash is also twice as fast
  // (bench_perception --benchmark_filter=Downsample).
  Cloud::Ptr out(new Cloud);
  if (cloud.empty()) return out;
  if (config_.voxel_laser_priority) {
    *out = detail::SparseVoxels(cloud, config_.voxel_leaf_m, &is_laser_point).take_means();
    out->header = cloud.header;
    return out;
  }
  const auto leaf = static_cast<float>(config_.voxel_leaf_m);
  pcl::VoxelGrid<pcl::PointXYZRGB> grid;
  grid.setInputCloud(borrow(cloud));
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*out);
  return out;
}

namespace {

// Whether PCL's ICP would stop at its first iteration for want of
// correspondences: fewer than its minimum of 3 source points, moved by the
// guess, have a target point within max_correspondence (its estimator's
// nearest neighbour, from the same grid). It then returns unconverged, the
// guess standing, after printing "Not enough correspondences found" on
// stderr; the caller takes that outcome without the call.
bool icp_would_starve(const Cloud& source, const Eigen::Isometry3d& guess, const detail::GridSearch& target,
                      double max_correspondence_m) {
  const Eigen::Matrix4f m = guess.matrix().cast<float>();
  const auto max_d2 = static_cast<float>(max_correspondence_m * max_correspondence_m);
  pcl::Indices index(1);
  std::vector<float> d2(1);
  int found = 0;
  for (const auto& p : source) {
    pcl::PointXYZRGB q = p;
    q.getVector3fMap() = m.topLeftCorner<3, 3>() * p.getVector3fMap() + m.topRightCorner<3, 1>();
    if (target.nearestKSearch(q, 1, index, d2) > 0 && d2[0] <= max_d2 && ++found >= 3) return false;
  }
  return true;
}

// The voxels above the floor: what ICP registers (FusionConfig::icp_planar).
Cloud::Ptr above_floor(const Cloud& voxels, double min_height) {
  Cloud::Ptr out(new Cloud);
  for (const auto& p : voxels) {
    if (static_cast<double>(p.z) > min_height) out->push_back(p);
  }
  return out;
}

}  // namespace

RegistrationTarget CloudFusion::prepare_target(Cloud::ConstPtr voxels) const {
  auto impl = std::make_unique<RegistrationTarget::Impl>();
  impl->voxels = std::move(voxels);
  impl->structure = above_floor(*impl->voxels, config_.icp_min_height_m);
  impl->voxel_grid = std::make_shared<detail::RadiusGrid>(*impl->voxels, config_.correspondence_distance_m);
  impl->structure_grid = std::make_shared<detail::GridSearch>(config_.icp_max_correspondence_m);
  impl->structure_grid->setInputCloud(impl->structure);
  return RegistrationTarget(std::move(impl));
}

Registration CloudFusion::register_past(const Cloud& past_voxels, const Eigen::Isometry3d& guess,
                                        const RegistrationTarget& target) const {
  Registration r;
  r.past_in_current = guess;
  const RegistrationTarget::Impl& t = *target.impl_;
  if (past_voxels.empty() || t.voxels->empty()) return r;

  // Line 16: ICP (PCL's) from the odometry guess, so that it only has to
  // correct the odometry's error; on the structure above the floor, in x, y
  // and yaw (FusionConfig::icp_planar). Without enough structure in view the
  // odometry is all there is.
  Cloud::Ptr source = above_floor(past_voxels, config_.icp_min_height_m);
  // Three parameters need far fewer than the thousands of voxels a dense
  // stereo cloud has; every n-th one keeps the spread (and the determinism).
  const auto max_points = static_cast<std::size_t>(std::max(config_.icp_max_points, 3));
  if (source->size() > max_points) {
    Cloud::Ptr thinned(new Cloud);
    thinned->reserve(max_points);
    for (std::size_t i = 0; i < max_points; ++i) thinned->push_back((*source)[i * source->size() / max_points]);
    source = thinned;
  }
  const auto min_points = static_cast<std::size_t>(std::max(config_.icp_min_points, 3));
  if (config_.icp_max_iterations > 0 && source->size() >= min_points && t.structure->size() >= min_points &&
      !icp_would_starve(*source, guess, *t.structure_grid, config_.icp_max_correspondence_m)) {
    using Icp = pcl::IterativeClosestPoint<pcl::PointXYZRGB, pcl::PointXYZRGB>;
    Icp icp;
    if (config_.icp_planar) {
      using Planar = pcl::registration::TransformationEstimation2D<pcl::PointXYZRGB, pcl::PointXYZRGB>;
      icp.setTransformationEstimation(Icp::TransformationEstimationPtr(new Planar));
    }
    icp.setInputSource(source);
    icp.setInputTarget(t.structure);
    icp.setSearchMethodTarget(t.structure_grid, true);  // built once per cycle
    icp.setMaximumIterations(config_.icp_max_iterations);
    icp.setMaxCorrespondenceDistance(config_.icp_max_correspondence_m);
    icp.setTransformationEpsilon(config_.icp_step_tolerance_m * config_.icp_step_tolerance_m);  // PCL's is squared (m^2)
    Cloud aligned;
    icp.align(aligned, guess.matrix().cast<float>());
    r.icp_run = true;
    r.icp_converged = icp.hasConverged();
    if (r.icp_converged) {
      r.past_in_current.matrix() = icp.getFinalTransformation().cast<double>();
      // Keep the rotation orthonormal after the float round trip.
      r.past_in_current.linear() = Eigen::Quaterniond(r.past_in_current.linear()).normalized().toRotationMatrix();
    }
  } else if (config_.icp_max_iterations > 0 && source->size() >= min_points && t.structure->size() >= min_points) {
    r.icp_run = true;  // what PCL's ICP would report: run, not converged, the guess stands
  }

  r.correspondence_fraction = correspondence_fraction(past_voxels, r.past_in_current, target);
  r.accepted = r.correspondence_fraction >= config_.min_correspondence_fraction;
  return r;
}

double CloudFusion::correspondence_fraction(const Cloud& past_voxels, const Eigen::Isometry3d& past_in_current,
                                            const RegistrationTarget& target) const {
  // "points are associated using the PCL implementation of kd-tree ... If the
  // number of points that have a corresponding element in the other point
  // cloud exceeds a certain threshold then the two point clouds will be
  // fused": unaligned clouds would overlay different scenes. All voxels
  // count here, the floor's too. "Has a correspondence" is "has a current
  // voxel within correspondence_distance", which detail::RadiusGrid answers
  // exactly as a kd-tree would, without FLANN's per-query cost.
  if (past_voxels.empty() || target.impl_->voxels->empty()) return 0.0;
  const Eigen::Isometry3f move = past_in_current.cast<float>();
  const auto d = static_cast<float>(config_.correspondence_distance_m);
  std::size_t matched = 0;
  for (const auto& p : past_voxels) {
    const Eigen::Vector3f q = move * p.getVector3fMap();
    matched += target.impl_->voxel_grid->any_within(q.x(), q.y(), q.z(), d);
  }
  return static_cast<double>(matched) / static_cast<double>(past_voxels.size());
}

const Cloud& CloudFusion::cycle(const drivers::StereoFrame& frame, const std::vector<TimedScan>& scans,
                                const drivers::Pose2D& odom_at_frame) {
  stats_ = FusionStats{};
  // Lines 2-9: P_t = P_L u P_C in base_link.
  const Cloud::Ptr stereo = stereo_to_base(frame, &stats_);
  const Cloud::Ptr laser = laser_to_base(scans, odom_at_frame, &stats_);
  const Cloud::Ptr fused = fuse(*laser, *stereo, &stats_);
  const Cloud::Ptr voxels = downsample(*fused);
  stats_.voxels = voxels->size();

  // Lines 10-22: the past clouds of V, each moved by odometry into the
  // current frame as ICP's initial guess, registered, checked and added.
  const Eigen::Isometry3d current_in_odom = drivers::to_isometry(odom_at_frame);
  output_ = *fused;
  if (!fifo_.empty()) {
    const RegistrationTarget target = prepare_target(voxels);
    stats_.structure_voxels = target.structure().size();
    // Line 16. With icp_every_past (the default) each past cloud is
    // registered from its own odometry guess. Without it, as the paper has
    // it: T_t^{t-1} by ICP between the newest past cloud and the current one,
    // "and to apply such transformation to all the clouds stored in V": the
    // correction ICP makes to the newest one's odometry pose moves every
    // past cloud (an identity when it fails the correspondence check).
    Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();  // in odom, applied on the left
    std::optional<Registration> newest;
    if (!config_.icp_every_past) {
      Past& last = fifo_.back();
      newest = register_past(*last.voxels, current_in_odom.inverse() * last.pose_in_odom, target);
      if (newest->accepted) correction = current_in_odom * newest->past_in_current * last.pose_in_odom.inverse();
    }
    Cloud moved;
    for (Past& past : fifo_) {
      const Eigen::Isometry3d guess = current_in_odom.inverse() * past.pose_in_odom;
      Registration r;
      if (config_.icp_every_past) {
        r = register_past(*past.voxels, guess, target);
      } else if (&past == &fifo_.back()) {
        r = *newest;
      } else {
        r.past_in_current = current_in_odom.inverse() * correction * past.pose_in_odom;
        r.correspondence_fraction = correspondence_fraction(*past.voxels, r.past_in_current, target);
        r.accepted = r.correspondence_fraction >= config_.min_correspondence_fraction;
      }
      stats_.correspondence_fractions.push_back(r.correspondence_fraction);
      stats_.icp_corrections_m.push_back((guess.inverse() * r.past_in_current).translation().norm());
      // Keep the correction: next cycle's guess starts from it. A past cloud
      // the check keeps out stays in V (a later cycle may match it again);
      // with one registration it moves with the others all the same.
      if (!config_.icp_every_past) {
        past.pose_in_odom = correction * past.pose_in_odom;
      } else if (r.accepted) {
        past.pose_in_odom = current_in_odom * r.past_in_current;
      }
      if (!r.accepted) {
        ++stats_.past_rejected;
        continue;
      }
      ++stats_.past_accepted;
      pcl::transformPointCloud(*past.points, moved, r.past_in_current.matrix().cast<float>());
      output_ += moved;
    }
  }
  // Lines 13-14 and 11: V keeps the last k - 1 clouds besides the current.
  if (config_.k > 1) {
    fifo_.push_back(Past{fused, voxels, current_in_odom});
    while (fifo_.size() > static_cast<std::size_t>(config_.k - 1)) fifo_.pop_front();
  }
  output_.header.stamp = static_cast<std::uint64_t>(frame.stamp_ns / 1000);  // PCL stamps are microseconds
  output_.header.frame_id = "base_link";
  stats_.output = output_.size();
  return output_;
}

}  // namespace perception
