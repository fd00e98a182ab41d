#pragma once
#include <map>
#include <tuple>
#include <vector>

#include "sim/geometry.h"

namespace render {

// A geometry's triangles as GL draws them: unindexed, each vertex carrying
// its facet's normal (flat shading; the facets are fine enough to look round).
struct Soup {
  std::vector<float> positions;  // x, y, z per vertex, shape frame (m)
  std::vector<float> normals;    // unit, per vertex
  int vertices = 0;
};

// Tessellations kept between frames. Keyed by the geometry's address and
// what it holds, so a model freed and another loaded at the same address
// cannot hand back stale triangles.
class MeshCache {
 public:
  const Soup& get(const sim::Geometry& geometry);

 private:
  using Key = std::tuple<const void*, std::size_t, double, double, double, const void*>;
  std::map<Key, Soup> soups_;
};

}  // namespace render
