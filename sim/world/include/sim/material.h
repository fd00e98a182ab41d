#pragma once
#include <array>
#include <string>

namespace sim {

// Surface properties shared by the renderer, the physics and the sensors.
struct Material {
  std::string name;
  std::array<double, 4> rgba = {0.7, 0.7, 0.7, 1.0};  // visual colour, each in [0, 1]
  double reflectivity = 0.5;  // laser remission in [0, 1]: 0 absorbs every beam (black), 1 a mirror-bright target
  bool round_metal = false;   // polished round profile: grazing beams scatter away (first paper, section 2)
  bool textureless = false;   // stereo block matching finds no texture on it
  double friction = 0.6;      // Coulomb coefficient, dimensionless
  double restitution = 0.0;   // bounce, in [0, 1]
};

}  // namespace sim
