#include "render/overlays.h"

namespace render {

Rgba colour_of(PointClass point_class) {
  switch (point_class) {
    case PointClass::kFloor: return {0.15f, 0.85f, 0.25f, 1.0f};
    case PointClass::kObstacle: return {0.95f, 0.15f, 0.10f, 1.0f};
    case PointClass::kStructure: return {0.20f, 0.45f, 1.00f, 1.0f};
    case PointClass::kOther: break;
  }
  return {0.6f, 0.6f, 0.6f, 1.0f};
}

Polyline driven_path(const std::vector<sim::TrajectorySample>& trajectory) {
  Polyline line;
  line.colour = {1.0f, 0.82f, 0.0f, 1.0f};
  for (const auto& s : trajectory) line.points.push_back(s.robot.pose.translation() + Eigen::Vector3d(0, 0, 0.01));
  return line;
}

}  // namespace render
