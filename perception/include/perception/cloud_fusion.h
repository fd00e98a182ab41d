#pragma once
// Sensor fusion and short-term accumulation of point clouds: Algorithm 1 of
// the second paper ("A Viewpoint Planning and Navigation Algorithm for Mobile
// Robots using Depth Images", section 3.2). Every cycle turns one stereo frame
// and the laser scans that arrived since the previous frame into one fused
// cloud P_t in base_link (NaN removal, SOR and the near cut on the camera's
// points, the laser's points by equation (3) of the first paper, fusion with
// priority to the laser), then adds those of the last k - 1 fused clouds
// that ICP aligns to it and that pass the correspondence check.
// Where this departs from the paper, and why (details at the fields):
// - ICP registers each past cloud from its odometry guess (the paper
//   estimates T_t^{t-1} once and moves all of V with it: icp_every_past
//   false, which the viewpoint family passes less often), in x, y and yaw
//   on the voxels above the floor (icp_planar).
// - The filters run in the optical frame and the near cut before SOR's
//   statistics (the rigid move commutes with them; SOR still sees every
//   valid point as a neighbour).
// - Neighbour queries (SOR's k-NN, the laser's priority, ICP's and the
//   correspondence check's) come from src/neighbour_search.h, not FLANN's
//   kd-tree, whose per-query OpenMP region costs 8x the search itself here.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cstddef>
#include <deque>
#include <memory>
#include <vector>

#include "config/yaml_node.h"
#include "drivers/laser_scan.h"
#include "drivers/pose2d.h"
#include "drivers/stereo_frame.h"
#include "perception/laser_projection.h"

namespace perception {

using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

// The Pioneer's left camera optical frame (z forward, x right, y down) in
// base_link: URDF link stereo_left (x forward, y left, z up) at
// (-0.01, 0.06, 0.522) with x_opt = -y_link, y_opt = -z_link, z_opt = x_link.
// Section 3.1: the camera's extrinsics, from calibration on the real robot.
Eigen::Isometry3d pioneer_stereo_left_optical_in_base();

// Where the stereo pair's left optical frame sits on the robot, and what the
// pair images (perception::CameraView turns this into a view volume; a
// StereoFrame's intrinsics give the same more exactly, camera_view.h). The
// defaults are the Pioneer's: sim's stereo config (320 x 240 pixels, hfov_deg
// 20, square pixels) and the URDF's stereo_left/stereo_right 0.12 m apart.
struct CameraMount {
  Eigen::Isometry3d optical_in_base = pioneer_stereo_left_optical_in_base();  // (m)
  double hfov_deg = 20.0;     // horizontal field of view, image edge to edge (deg)
  double vfov_deg = 15.0668;  // vertical: 2 atan(tan(hfov / 2) * height / width) (deg)
  double baseline_m = 0.12;   // the right camera on the left optical frame's +x; 0: one camera (m)
};

// Whether `p` is a laser return in a fused cloud: CloudFusion colours them
// (255, 96, 0), a colour the stereo pair's points keep only by chance. A
// voxel mean of laser points alone keeps it (the mean of equal channels);
// one that mixes both sensors' points does not, and counts as the camera's.
bool is_laser_point(const pcl::PointXYZRGB& p);

// Parameters of Algorithm 1. Defaults after section 3.2 (k, SOR, the near
// cut) and the experiments of section 6 (5 m range as costmap_2d's
// obstacle_range in Table 1).
struct FusionConfig {
  int k = 5;                              // fused clouds accumulated, the current one included (clouds)
  double voxel_leaf_m = 0.03;             // voxel grid edge before ICP (m)
  // A voxel the laser hit keeps the mean of the laser's points only (true),
  // or one mean of all its points, PCL's VoxelGrid (false). The mean of both
  // carries neither sensor's colour, so the detector and the costmap lose
  // the laser's hits wherever camera points share their voxel (the default
  // since the viewpoint family passes better with it: docs/viewpoint.md).
  bool voxel_laser_priority = true;
  // The matcher's speckle filter on the frame's disparity (src/speckle_filter.h;
  // stereo_image_proc's defaults are 100 and 4): regions of at most
  // speckle_size pixels, neighbours within speckle_range of disparity, are
  // dropped. 0: off (the default until the viewpoint family passes with it:
  // issue 13's note), and off for a frame without a disparity image.
  int speckle_size = 0;                   // (pixels)
  double speckle_range_px = 4.0;          // (pixels of disparity)
  bool sor_enabled = true;                // statistical outlier removal on the stereo cloud (Algorithm 1, line 5)
  int sor_mean_k = 20;                    // SOR neighbours per point (points)
  double sor_stddev = 1.0;                // SOR threshold: mean distance + this many standard deviations (1)
  double near_cut_m = 0.4;                // stereo points with depth below this are dropped: too noisy (m)
  double far_cut_m = 5.0;                 // and beyond this (m)
  double laser_priority_radius_m = 0.05;  // stereo points this close to a laser point are dropped (m)
  int icp_max_iterations = 20;            // ICP iterations per past cloud (iterations)
  // ICP stops once an iteration moves the cloud less than this (and turns it
  // less than PCL's default 0.26 degrees).
  double icp_step_tolerance_m = 1e-4;
  double icp_max_correspondence_m = 0.1;  // ICP ignores pairs farther apart (m)
  // The robot drives on the floor: between two clouds only x, y and yaw
  // change, and the floor itself says nothing about them, while point-to-point
  // ICP lets the differently sampled laser lines on it drag a cloud along it
  // (1 to 3 cm per cycle in the simulated empty room, with exact odometry).
  // So ICP estimates x, y, yaw (PCL's TransformationEstimation2D) on the
  // voxels above the floor only.
  bool icp_planar = true;                 // x, y, yaw only; false: full 6 DOF (SVD)
  double icp_min_height_m = 0.05;         // voxels at or below this height in base_link are floor, not used by ICP (m)
  int icp_min_points = 10;                // fewer voxels above the floor in either cloud: the odometry guess stands (points)
  int icp_max_points = 1000;              // ICP's source: at most this many voxels above the floor, evenly picked (points)
  // true: every past cloud is registered from its own odometry guess, k - 1
  // ICPs a cycle. false: line 16 as the paper has it, ICP estimates T_t^{t-1}
  // between the newest past cloud and the current one, and its correction of
  // that cloud's odometry pose moves all of V ("apply such transformation to
  // all the clouds stored in V"). The paper's way is 11 % faster
  // (box_against_wall: 4.9 -> 4.3 s) but each cycle's registration error
  // carries into every older cloud: over the viewpoint family x 10 seeds it
  // passed 140 of 160 against 148 (table_overhang 9 -> 4/10, two_boxes
  // 9 -> 6/10; docs/architecture.md).
  bool icp_every_past = true;
  double correspondence_distance_m = 0.05;   // a past point "has a correspondence" within this (m)
  double min_correspondence_fraction = 0.5;  // a past cloud joins when at least this fraction of it does (1)
};

// Reads a `fusion:` mapping; every field optional, unknown keys and values
// out of range rejected with file:line.
FusionConfig load_fusion_config(const config::YamlNode& node);

// Laser scans with the odometry pose at each scan (the pose at the scan's
// centre beam, drivers::scan_middle_ns), so that a scan taken while driving
// lands where it was measured.
struct TimedScan {
  drivers::LaserScan scan;
  drivers::Pose2D odom;  // base_link in the odom frame at scan_middle_ns(scan) (m, rad)
};

// Counters of the last cycle, stage by stage (points unless noted).
struct FusionStats {
  std::size_t stereo_pixels = 0;     // points in the stereo frame
  std::size_t stereo_valid = 0;      // after NaN removal
  std::size_t stereo_in_range = 0;   // after the near/far cut
  std::size_t stereo_filtered = 0;   // after SOR
  std::size_t laser_points = 0;      // laser returns (max-range beams dropped)
  std::size_t stereo_fused = 0;      // stereo points left after the laser's priority
  std::size_t fused = 0;             // the current fused cloud P_t
  std::size_t voxels = 0;            // its voxel grid (correspondence target)
  std::size_t structure_voxels = 0;  // the voxels above the floor (ICP target)
  std::size_t past_accepted = 0;     // past clouds added (clouds)
  std::size_t past_rejected = 0;     // past clouds the correspondence check kept out (clouds)
  std::size_t output = 0;            // the accumulated cloud
  std::vector<double> correspondence_fractions;  // per past cloud, oldest first (1)
  std::vector<double> icp_corrections_m;         // per past cloud: how far ICP moved it from the odometry guess (m)
};

// The current voxel cloud prepared as a registration target (made by
// CloudFusion::prepare_target): the neighbour grids are built once per cycle
// and shared by every past cloud's ICP and correspondence check.
class RegistrationTarget {
 public:
  ~RegistrationTarget();
  RegistrationTarget(RegistrationTarget&&) noexcept;
  RegistrationTarget& operator=(RegistrationTarget&&) noexcept;

  const Cloud& voxels() const;     // all of them
  const Cloud& structure() const;  // those above the floor

 private:
  friend class CloudFusion;
  struct Impl;
  explicit RegistrationTarget(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// One past cloud registered against the current one.
struct Registration {
  Eigen::Isometry3d past_in_current = Eigen::Isometry3d::Identity();  // ICP's result, or the guess (m)
  bool icp_run = false;        // false: too little structure, past_in_current is the guess
  bool icp_converged = false;
  double correspondence_fraction = 0.0;  // past voxels with a current voxel within correspondence_distance_m (1)
  bool accepted = false;
};

// Algorithm 1. Deterministic: no clock, no randomness; the same inputs give
// the same cloud. The stage functions are public so that benches can time
// them one by one; cycle() composes them.
class CloudFusion {
 public:
  CloudFusion(const FusionConfig& config, const CameraMount& camera, const LaserMount& laser);
  ~CloudFusion();

  // One cycle: `frame`, the scans since the previous cycle and the odometry
  // pose at the frame's stamp. Returns the accumulated cloud in the current
  // base_link frame; valid until the next call.
  const Cloud& cycle(const drivers::StereoFrame& frame, const std::vector<TimedScan>& scans,
                     const drivers::Pose2D& odom_at_frame);

  const FusionStats& stats() const { return stats_; }
  const FusionConfig& config() const { return config_; }
  std::size_t stored_clouds() const { return fifo_.size(); }  // past clouds in the FIFO
  void reset();  // forgets the FIFO

  // --- Stages (section 3.2, Algorithm 1) -----------------------------------
  // Lines 3-8 for the camera: NaN removal, near/far cut, SOR, base_link;
  // SOR's neighbours from the image when the frame's cloud is organized.
  Cloud::Ptr stereo_to_base(const drivers::StereoFrame& frame, FusionStats* stats) const;
  // Lines 2-3 for the laser: equation (3) per scan, max-range beams dropped,
  // each scan moved by its odometry shift into base_link at `odom_at_frame`.
  Cloud::Ptr laser_to_base(const std::vector<TimedScan>& scans, const drivers::Pose2D& odom_at_frame,
                           FusionStats* stats) const;
  // Line 9 with priority to the laser: stereo points within
  // laser_priority_radius_m of a laser point are dropped.
  Cloud::Ptr fuse(const Cloud& laser, const Cloud& stereo, FusionStats* stats) const;
  // The voxel grid (mean point per voxel) ICP runs on.
  Cloud::Ptr downsample(const Cloud& cloud) const;
  // The current cloud's voxels as the target of register_past().
  RegistrationTarget prepare_target(Cloud::ConstPtr voxels) const;
  // Lines 16-19 for one past cloud: ICP from `guess` (the odometry shift),
  // then the correspondence check (section 3.2's "kd-tree" association).
  Registration register_past(const Cloud& past_voxels, const Eigen::Isometry3d& guess,
                             const RegistrationTarget& target) const;
  // The correspondence check alone: the share of the past voxels, moved by
  // past_in_current, with a current voxel within correspondence_distance_m.
  double correspondence_fraction(const Cloud& past_voxels, const Eigen::Isometry3d& past_in_current,
                                 const RegistrationTarget& target) const;

 private:
  struct Past {
    Cloud::Ptr points;               // fused cloud in base_link at its time (m)
    Cloud::Ptr voxels;               // its voxel grid
    Eigen::Isometry3d pose_in_odom;  // base_link at its time in odom, refined by ICP (m)
  };

  FusionConfig config_;
  CameraMount camera_;
  LaserMount laser_;
  std::deque<Past> fifo_;  // oldest first, at most k - 1
  Cloud output_;
  FusionStats stats_;
};

}  // namespace perception
