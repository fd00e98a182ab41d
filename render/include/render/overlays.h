#pragma once
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "sim/trajectory.h"

namespace render {

// Overlays come in as plain data, so the renderer never depends on the
// robot stack: whoever holds the stack's maps copies them in here.

using Rgba = std::array<float, 4>;  // each in [0, 1]; alpha blends

// What a laser point is, for its colour.
enum class PointClass { kFloor, kObstacle, kStructure, kOther };
Rgba colour_of(PointClass point_class);  // floor green, obstacle red, structure blue, other grey

struct LaserPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // world (m)
  PointClass point_class = PointClass::kOther;
};

// A planned path or a driven trajectory.
struct Polyline {
  std::vector<Eigen::Vector3d> points;  // world (m), drawn in order
  Rgba colour = {1.0f, 0.82f, 0.0f, 1.0f};
  float width_px = 2.0f;                // (pixels)
};

// A map given as points (the virtual obstacle and structure maps).
struct PointSet {
  std::vector<Eigen::Vector3d> points;  // world (m)
  Rgba colour = {1.0f, 1.0f, 1.0f, 1.0f};
  float size_px = 3.0f;                 // (pixels)
};

// A map given as a grid of costs (the costmap), drawn as flat cells.
struct Grid2D {
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // world x, y of cell (0, 0)'s lower corner (m)
  double resolution_m = 0.05;                          // cell side (m)
  int width = 0;                                       // cells along world x
  int height = 0;                                      // cells along world y
  double z_m = 0.01;                                   // height the cells are drawn at (m)
  std::vector<float> cost;                             // width * height, x fastest: 0 free .. 1 lethal; NaN unknown (not drawn)
  Rgba colour = {1.0f, 0.0f, 1.0f, 0.6f};              // of a cost-1 cell; alpha scales with the cost
};

// An axis-aligned box (a detected object), drawn as its 12 edges.
struct Box3 {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // world (m)
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  // world (m)
  Rgba colour = {0.0f, 1.0f, 1.0f, 1.0f};
};

struct GoalPose {
  double x_m = 0.0;      // world (m)
  double y_m = 0.0;      // world (m)
  double yaw_rad = 0.0;  // heading (rad)
};

struct Overlays {
  std::vector<LaserPoint> laser_points;
  float laser_point_size_px = 3.0f;   // (pixels)
  std::vector<PointSet> point_sets;   // obstacle and structure maps
  std::vector<Grid2D> grids;          // costmap, maps as grids
  std::vector<Polyline> polylines;    // planned path, driven trajectory
  std::vector<Box3> boxes;            // detected objects
  std::optional<GoalPose> goal;
  bool always_on_top = false;         // skip the depth test: paths under a table stay visible from above
};

// The robot's true base path from a run's trajectory, 1 cm above its floor.
Polyline driven_path(const std::vector<sim::TrajectorySample>& trajectory);

}  // namespace render
