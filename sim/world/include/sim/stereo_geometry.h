#pragma once
#include <string>

namespace sim {

// Where the stereo pair sits and what it images: the part of the stereo
// configuration a renderer needs to see exactly the sensor's pixels. A plain
// header of the world library (the renderer links the world only); the
// sensor's StereoConfig adds the matcher and its noise.
struct StereoGeometry {
  std::string left_link = "stereo_left";    // URDF links of the two cameras (x forward)
  std::string right_link = "stereo_right";  // the baseline is their distance
  int width = 320;                          // pixels
  int height = 240;                         // pixels
  double hfov_deg = 20.0;                   // horizontal field of view (deg)
};

}  // namespace sim
