#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/stereo_geometry.h"
#include "sim/world.h"

namespace render {

enum class Projection { kPerspective, kOrthographic };

// Where a camera is and how it projects. The image size is the Renderer's;
// a perspective camera has square pixels, fx = (width / 2) / tan(hfov / 2)
// and its principal point at the image centre, as sim::StereoCamera has it,
// so a Renderer of the stereo config's size sees exactly the sensor's pixels.
struct CameraSpec {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // optical frame in the world: z forward, x right, y down (m)
  Projection projection = Projection::kPerspective;
  double hfov_deg = 60.0;             // horizontal field of view, perspective (deg)
  double ortho_half_width_m = 5.0;    // orthographic: half the extent along the image x that must show (m)
  double ortho_half_height_m = 5.0;   // orthographic: half the extent along the image y that must show (m)
  double near_m = 0.05;               // clip distance (m)
  double far_m = 50.0;                // clip distance (m)
  bool show_robot = true;             // false for the robot's own cameras: the simulated pair does not see the robot
};

// Axis-aligned bounds of every visual of the world (m).
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};
Bounds visual_bounds(const sim::World& world);

// The optical frame at `eye` looking at `target` (at least 1 mm away), image
// y toward the world's -z; straight down or up, image x along world +x.
Eigen::Isometry3d look_at_pose(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

// Orthographic, straight down, north (world +y) up, showing at least `region`
// (x, y; m) widened by `widen` (1.02: 1% more on each side), from above
// everything in `world` so no table top is cut off.
CameraSpec top_view(const Bounds& region, const Bounds& world, double widen = 1.0);

// The names resolve_camera knows, in a fixed order.
const std::vector<std::string>& camera_names();

// The camera `name` for the world as it is now:
//   world         fixed, high to the south-west of the focus, looking at its centre
//   chase         behind and above the robot, looking past it
//   top           orthographic, straight down over the focus, north up
//   stereo_left   the robot's stereo cameras: mount and field of view from `stereo`
//   stereo_right
// The focus is what the picture is about (the robot's path, the bodies and
// regions the assertions name); without one, the world's visual bounds. On
// the papers' 20 x 20 m floors the bounds would make the experiment a speck.
// Throws std::invalid_argument for another name (listing the valid ones) or a
// robot camera in a world without a robot.
CameraSpec resolve_camera(const std::string& name, const sim::World& world, const sim::StereoGeometry& stereo = {},
                          const Bounds* focus = nullptr);

}  // namespace render
