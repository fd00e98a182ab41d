#pragma once
// A body's true extent as seen from a pose in the floor plane: what
// ends_at_viewpoint computes paper 2's viewpoint from, and targets the
// body's true centre from.
#include <Eigen/Geometry>
#include <string>

#include "drivers/pose2d.h"
#include "sim/world.h"

namespace sim {

// The bounds of the body's collision shapes, where it is now, projected on
// the axes of `frame` (a pose in the world plane): x along the frame's
// heading, y to its left (m). Boxes and meshes by their corners and
// vertices, spheres exactly, cylinders by 64 points on each rim (at most
// 0.12% of the radius short). @throws std::invalid_argument for an unknown body.
Eigen::AlignedBox2d body_extent_in_frame(const World& world, const std::string& body, const drivers::Pose2D& frame);

}  // namespace sim
