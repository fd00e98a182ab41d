#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/point_cloud.h"
#include "drivers/sim_time.h"

namespace drivers {

// What a stereo pair's block matcher delivers for one frame: the disparity
// of each left-image pixel and the organized cloud it implies (second paper,
// section 3). Missing depth is NaN in both.
struct StereoFrame {
  TimeNs stamp_ns = 0;                        // exposure time (ns)
  std::string frame = "stereo_left_optical";  // left camera, z forward, x right, y down
  std::uint32_t width = 0;                    // pixels
  std::uint32_t height = 0;                   // pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;      // left intrinsics (pixels)
  double baseline_m = 0.0;                    // between the optical centres (m)
  std::vector<float> disparity_px;            // row-major, width * height; NaN = no match (pixels)
  PointCloud cloud;                           // organized, in `frame` (m)
};

}  // namespace drivers
