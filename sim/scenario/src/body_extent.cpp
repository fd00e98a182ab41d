#include "body_extent.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>
#include <vector>

namespace sim {
namespace {

constexpr int kRimPoints = 64;

// Points of the shape whose projections bound it (in the shape frame, m).
std::vector<Eigen::Vector3d> support_points(const Geometry& geometry) {
  std::vector<Eigen::Vector3d> out;
  if (const auto* b = std::get_if<Box>(&geometry)) {
    const Eigen::Vector3d h = b->size / 2.0;
    for (int i = 0; i < 8; ++i) out.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  } else if (const auto* c = std::get_if<Cylinder>(&geometry)) {
    for (int i = 0; i < kRimPoints; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kRimPoints;
      for (double z : {-c->length / 2.0, c->length / 2.0}) out.emplace_back(c->radius * std::cos(a), c->radius * std::sin(a), z);
    }
  } else if (const auto* m = std::get_if<Mesh>(&geometry)) {
    for (const auto& v : m->mesh->vertices) out.push_back(v.cast<double>().cwiseProduct(m->scale));
  }
  return out;  // a sphere: its centre, widened by the radius below
}

}  // namespace

Eigen::AlignedBox2d body_extent_in_frame(const World& world, const std::string& body, const drivers::Pose2D& frame) {
  for (const BodyView& view : world.bodies()) {
    if (view.name != body) continue;
    Eigen::AlignedBox2d box;  // empty
    for (const PlacedGeometry& shape : view.shapes) {
      const Eigen::Isometry3d pose = view.pose * shape.pose;
      const auto* sphere = std::get_if<Sphere>(shape.geometry);
      const std::vector<Eigen::Vector3d> points = sphere ? std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero()} : support_points(*shape.geometry);
      const double widen = sphere ? sphere->radius : 0.0;
      for (const auto& p : points) {
        const Eigen::Vector2d q = drivers::apply_inverse(frame, (pose * p).head<2>());
        box.extend(q - Eigen::Vector2d::Constant(widen));
        box.extend(q + Eigen::Vector2d::Constant(widen));
      }
    }
    return box;
  }
  throw std::invalid_argument("no body '" + body + "' in the world");
}

}  // namespace sim
