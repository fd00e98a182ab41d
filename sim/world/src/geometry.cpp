#include "sim/geometry.h"

#include <numbers>

namespace sim {
namespace {
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;
}  // namespace

Eigen::Vector3d half_extents(const Geometry& geometry) {
  return std::visit(
      Overload{[](const Box& b) -> Eigen::Vector3d { return b.size / 2.0; },
               [](const Cylinder& c) -> Eigen::Vector3d { return {c.radius, c.radius, c.length / 2.0}; },
               [](const Sphere& s) -> Eigen::Vector3d { return Eigen::Vector3d::Constant(s.radius); },
               [](const Mesh& m) -> Eigen::Vector3d {
                 const Eigen::Vector3f lo = m.mesh->min, hi = m.mesh->max;
                 const Eigen::Vector3d a = lo.cast<double>().cwiseProduct(m.scale);
                 const Eigen::Vector3d b = hi.cast<double>().cwiseProduct(m.scale);
                 return a.cwiseAbs().cwiseMax(b.cwiseAbs());
               }},
      geometry);
}

double volume(const Geometry& geometry) {
  constexpr double pi = std::numbers::pi;
  return std::visit(
      Overload{[](const Box& b) { return b.size.prod(); },
               [&](const Cylinder& c) { return pi * c.radius * c.radius * c.length; },
               [&](const Sphere& s) { return 4.0 / 3.0 * pi * s.radius * s.radius * s.radius; },
               [](const Mesh& m) {
                 const Eigen::Vector3d size = (m.mesh->max - m.mesh->min).cast<double>().cwiseProduct(m.scale);
                 return size.cwiseAbs().prod();
               }},
      geometry);
}

const char* geometry_name(const Geometry& geometry) {
  return std::visit(Overload{[](const Box&) { return "box"; }, [](const Cylinder&) { return "cylinder"; },
                             [](const Sphere&) { return "sphere"; }, [](const Mesh&) { return "mesh"; }},
                    geometry);
}

}  // namespace sim
