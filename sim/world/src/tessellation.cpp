#include "sim/tessellation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {

int circle_segments(double radius, double tolerance_m) {
  if (radius <= tolerance_m) return 8;
  // Chord error of an n-gon: r (1 - cos(pi / n)).
  const double n = std::numbers::pi / std::acos(1.0 - tolerance_m / radius);
  return std::clamp(static_cast<int>(std::ceil(n)), 8, 512);
}

Triangles tessellate(const Geometry& geometry, double tolerance_m) {
  Triangles t;
  const auto add = [&t](float x, float y, float z) {
    t.vertices.emplace_back(x, y, z);
    return static_cast<std::uint32_t>(t.vertices.size() - 1);
  };
  if (const auto* b = std::get_if<Box>(&geometry)) {
    const Eigen::Vector3f h = (b->size / 2.0).cast<float>();
    for (int i = 0; i < 8; ++i) add(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
    t.indices = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  } else if (const auto* c = std::get_if<Cylinder>(&geometry)) {
    const int n = circle_segments(c->radius, tolerance_m);
    // Vertices on a circle of radius r / cos(pi/n) would overshoot; the
    // polygon is inscribed, so the surface is at most `tolerance` inside.
    const auto r = static_cast<float>(c->radius), h = static_cast<float>(c->length / 2.0);
    const std::uint32_t bottom = add(0, 0, -h), top = add(0, 0, h);
    const auto first = static_cast<std::uint32_t>(t.vertices.size());
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      const auto x = static_cast<float>(r * std::cos(a)), y = static_cast<float>(r * std::sin(a));
      add(x, y, -h);
      add(x, y, h);
    }
    for (int i = 0; i < n; ++i) {
      const std::uint32_t b0 = first + 2 * static_cast<std::uint32_t>(i), t0 = b0 + 1;
      const std::uint32_t b1 = first + 2 * static_cast<std::uint32_t>((i + 1) % n), t1 = b1 + 1;
      t.indices.push_back({b0, b1, t1});
      t.indices.push_back({b0, t1, t0});
      t.indices.push_back({bottom, b1, b0});
      t.indices.push_back({top, t0, t1});
    }
  } else if (const auto* s = std::get_if<Sphere>(&geometry)) {
    const int n = circle_segments(s->radius, tolerance_m);
    const int rings = std::max(4, n / 2);
    const auto r = static_cast<double>(s->radius);
    const std::uint32_t south = add(0, 0, static_cast<float>(-r));
    for (int k = 1; k < rings; ++k) {
      const double polar = std::numbers::pi * k / rings;
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        add(static_cast<float>(r * std::sin(polar) * std::cos(a)), static_cast<float>(r * std::sin(polar) * std::sin(a)),
            static_cast<float>(-r * std::cos(polar)));
      }
    }
    const std::uint32_t north = add(0, 0, static_cast<float>(r));
    const auto at = [n](int ring, int i) { return 1u + static_cast<std::uint32_t>((ring - 1) * n + (i % n)); };
    for (int i = 0; i < n; ++i) {
      t.indices.push_back({south, at(1, i + 1), at(1, i)});
      t.indices.push_back({north, at(rings - 1, i), at(rings - 1, i + 1)});
      for (int k = 1; k < rings - 1; ++k) {
        t.indices.push_back({at(k, i), at(k, i + 1), at(k + 1, i + 1)});
        t.indices.push_back({at(k, i), at(k + 1, i + 1), at(k + 1, i)});
      }
    }
  } else {
    const auto& m = std::get<Mesh>(geometry);
    const Eigen::Vector3f scale = m.scale.cast<float>();
    for (const auto& v : m.mesh->vertices) t.vertices.push_back(v.cwiseProduct(scale));
    t.indices = m.mesh->triangles;
  }
  return t;
}

}  // namespace sim
