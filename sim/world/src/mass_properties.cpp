#include "sim/mass_properties.h"

#include <Eigen/Eigenvalues>

namespace sim {
namespace {

Eigen::Matrix3d solid_inertia_in_own_frame(const Geometry& geometry, double m) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  if (const auto* c = std::get_if<Cylinder>(&geometry)) {
    const double r2 = c->radius * c->radius, h2 = c->length * c->length;
    d = {m * (3 * r2 + h2) / 12.0, m * (3 * r2 + h2) / 12.0, m * r2 / 2.0};
  } else if (const auto* s = std::get_if<Sphere>(&geometry)) {
    d = Eigen::Vector3d::Constant(0.4 * m * s->radius * s->radius);
  } else {
    // Boxes exactly; meshes as their bounding box, which is what a scene
    // author can reason about.
    const Eigen::Vector3d size = 2.0 * half_extents(geometry);
    const Eigen::Vector3d s2 = size.cwiseProduct(size);
    d = {m * (s2.y() + s2.z()) / 12.0, m * (s2.x() + s2.z()) / 12.0, m * (s2.x() + s2.y()) / 12.0};
  }
  return d.asDiagonal();
}

}  // namespace

MassProperties solid(const Geometry& geometry, const Eigen::Isometry3d& pose, double mass_kg) {
  MassProperties out;
  out.mass_kg = mass_kg;
  Eigen::Vector3d centre = pose.translation();
  if (const auto* mesh = std::get_if<Mesh>(&geometry)) {
    const Eigen::Vector3d mid = ((mesh->mesh->min + mesh->mesh->max) / 2.0f).cast<double>().cwiseProduct(mesh->scale);
    centre = pose * mid;
  }
  out.com = centre;
  const Eigen::Matrix3d r = pose.linear();
  out.inertia = r * solid_inertia_in_own_frame(geometry, mass_kg) * r.transpose();
  return out;
}

MassProperties combine(const std::vector<MassProperties>& parts) {
  MassProperties out;
  for (const auto& p : parts) {
    out.mass_kg += p.mass_kg;
    out.com += p.mass_kg * p.com;
  }
  if (out.mass_kg <= 0.0) return out;
  out.com /= out.mass_kg;
  for (const auto& p : parts) {
    const Eigen::Vector3d d = p.com - out.com;
    out.inertia += p.inertia + p.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

MassProperties transformed(const MassProperties& part, const Eigen::Isometry3d& transform) {
  MassProperties out = part;
  out.com = transform * part.com;
  out.inertia = transform.linear() * part.inertia * transform.linear().transpose();
  return out;
}

PrincipalFrame principal(const MassProperties& part) {
  PrincipalFrame out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (part.inertia + part.inertia.transpose()));
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // keep it a rotation
  // A diagonal inertia keeps the reference axes, so simple bodies keep their frame.
  const Eigen::Matrix3d off = part.inertia - Eigen::Matrix3d(part.inertia.diagonal().asDiagonal());
  if (off.cwiseAbs().maxCoeff() <= 1e-12 * std::max(1e-12, part.inertia.cwiseAbs().maxCoeff())) {
    axes = Eigen::Matrix3d::Identity();
    out.moments = part.inertia.diagonal();
  } else {
    out.moments = solver.eigenvalues();
  }
  out.frame.linear() = axes;
  out.frame.translation() = part.com;
  return out;
}

}  // namespace sim
