#pragma once
// The viewpoint stack's fused cloud split per sensor for the local costmap
// (issue 13, item 3; paper 2, sections 3.2 and 4): the costmap forgets and
// clears only what a sensor observes, so each point goes with its sensor's
// view.
#include <vector>

#include "drivers/stereo_frame.h"
#include "nav/local_costmap.h"
#include "perception/cloud_fusion.h"
#include "stack/viewpoint_stack.h"

namespace stack {

// Two observations in base_link: the laser's points (perception::is_laser_point)
// from the mount's t_s with the level scanner's fan (aperture and range from
// the cycle's scans; no scans: a fan that observes nothing), and the camera's
// points from the left optical centre with its frustum (fields of view from
// the frame's intrinsics, depths between the fusion's near and far cuts).
// The accumulated cloud's past points go with the sensor that took them.
std::vector<nav::CostmapObservation> costmap_observations(const perception::Cloud& cloud,
                                                          const drivers::StereoFrame& frame,
                                                          const std::vector<perception::TimedScan>& scans,
                                                          const ViewpointStackConfig& config);

}  // namespace stack
