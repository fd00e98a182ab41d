#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/sim_time.h"

namespace drivers {

struct PointXYZRGB {
  float x = 0, y = 0, z = 0;  // (m); NaN for a missing point of an organized cloud
  std::uint8_t r = 0, g = 0, b = 0;
};

// A point cloud; organized (height > 1, row-major) or a plain list (height 1).
struct PointCloud {
  TimeNs stamp_ns = 0;               // acquisition time (ns)
  std::string frame;                 // frame the points are in
  std::uint32_t width = 0;           // points per row
  std::uint32_t height = 1;          // rows
  std::vector<PointXYZRGB> points;   // width * height
};

}  // namespace drivers
