#pragma once
// Obstacle maps with points placed by hand, for the behaviours' tests.
#include <Eigen/Core>
#include <initializer_list>

#include "nav/reactive_config.h"
#include "perception/virtual_map.h"

namespace nav::test {

inline perception::VirtualMap map_with(std::initializer_list<Eigen::Vector3d> points) {
  perception::VirtualMap m(perception::MapType::kObstacle, perception::MapConfig{});
  for (const auto& p : points) m.insert(p);
  return m;
}

// Points every `step_m` along the segment from `a` to `b` (base_link, on the floor).
inline void add_segment(perception::VirtualMap* m, Eigen::Vector2d a, Eigen::Vector2d b, double step_m = 0.005) {
  const double n = std::max(1.0, (b - a).norm() / step_m);
  for (int i = 0; i <= static_cast<int>(n); ++i) {
    const Eigen::Vector2d p = a + (b - a) * (i / n);
    m->insert({p.x(), p.y(), 0.0});
  }
}

// The defaults with the 2 cm sweep margin the tests' hand-placed points were
// laid out for (the default is 5 cm: artificial stair obstacles lie a few cm
// beyond the real edge).
inline ReactiveConfig laid_out_config() {
  ReactiveConfig c;
  c.sweep_margin_m = 0.02;
  return c;
}

}  // namespace nav::test
