#pragma once

namespace sim {

// The assertion tests' world: a floor, a box 1.5 m ahead of the robot's
// start, a can beside the lane.
inline constexpr const char* kLaneWorld = R"(name: lane
floor: {size: [8, 8]}
bodies:
  - {name: box, static: true, pose: {xyz: [1.5, 0, 0.2]}, shapes: [{box: [0.3, 1.0, 0.4]}]}
  - {name: can, mass: 0.35, pose: {xyz: [0.5, 1.0, 0.0605]}, shapes: [{cylinder: {radius: 0.033, length: 0.12}}]}
)";

}  // namespace sim
