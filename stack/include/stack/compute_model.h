#pragma once
// The computing time of the second paper's stack on its hardware, for Table
// 3's two rows (sec. 6): (a) everything on the robot's laptop, (b) the point
// cloud processing on a workstation. The paper explains row (a)'s failures
// by it: "the robot requires a new command before the time-out elapses,
// otherwise it stops and performs a shaky motion. When the new command is
// not received, the odometry error increases due to the irregular motion
// ... a temporal mismatch between the current map and the aligned point
// cloud may thus result into map inconsistencies."
//
// The model charges sim time, never wall time: each host is one processor
// that runs one job at a time, in order of release (a ROS node's single
// callback queue); a stereo frame's processing (Algorithms 1 and 2, the
// costmap update) is a job whose cost grows with what it processes, and its
// results (cloud, costmap, objects) appear only when it ends, registered at
// the odometry of that moment, as a late-arriving cloud is; a control step
// (one DWA cycle) is a job too, and its command reaches the base when it
// ends. On one host a long frame job holds the control steps back, the
// base's watchdog (robot.yaml drive.command_timeout) stops the robot between
// commands. Frames that arrive while their host is busy wait, the newest
// only (a subscriber queue of one).
#include "config/yaml_node.h"
#include "drivers/sim_time.h"

namespace stack {

struct ComputeModelConfig {
  bool enabled = false;
  // Costs on the robot's laptop (Intel Core i7-2620M 2.7 GHz), calibrated on
  // the Figure 5 scene as the simulated pair sees it from the start (19,400
  // stereo points, four past clouds): the full Algorithm 1 with the data
  // acquisition takes the paper's 6.44 s, and "almost halves" without SOR
  // (3.44 s; sec. 3.2).
  double frame_s = 0.6;             // acquisition, NaN removal, cuts, fusion, per frame (s)
  double sor_s_per_kpoint = 0.155;  // statistical outlier removal per 1000 stereo points (s)
  double icp_s_per_cloud = 0.6;     // registering one past cloud (s)
  double detect_s = 0.44;           // Algorithm 2 and the costmap update (s)
  double control_s = 0.03;          // one DWA cycle (s)
  // Row (b): the frame jobs run on a workstation (Intel Core i7-3770 3.6 GHz)
  // this many times faster, and a frame goes there and its results come
  // back: the simplified pipeline (no SOR) then takes 0.91 s, the paper's
  // "under 1 s".
  bool distributed = false;
  double workstation_speed = 4.0;   // (1)
  double network_s = 0.05;          // (s)
};

// Reads a `compute:` mapping (every field optional; `enabled` implied).
ComputeModelConfig load_compute_model_config(const config::YamlNode& node);

// What one frame job costs (ns), on the host it runs on.
drivers::TimeNs frame_job_ns(const ComputeModelConfig& c, std::size_t stereo_points, std::size_t past_clouds, bool sor);
// One control step (ns), on the laptop.
drivers::TimeNs control_job_ns(const ComputeModelConfig& c);

}  // namespace stack
