#pragma once
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/material.h"
#include "sim/world.h"

namespace sim {

struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();     // world (m)
  Eigen::Vector3f direction = Eigen::Vector3f::UnitX(); // world, unit
  float max_range_m = 100.0f;                           // (m)
};

struct RayHit {
  float range_m = std::numeric_limits<float>::infinity();  // from the origin (m); infinity when nothing is hit
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();        // world, unit, facing the ray
  const Material* material = nullptr;
  int body = -1;  // index into World::bodies(); -1 when nothing is hit
  bool hit() const { return body >= 0; }
};

// nodsim's ray caster: an Embree BVH over the World's collision shapes as
// triangles (tessellate(): boxes and meshes exact, cylinders and spheres
// within 0.05 mm). Static bodies share one scene; each dynamic body is an
// instance whose transform sync() copies from the world.
// Batches split over threads write only their own results, so the output is
// the same for any thread count. sync() only records the bodies' poses; a
// cast hands them to Embree (a rebuild of its top-level BVH) when its rays
// may pass near a body that moved, so casts are not const and one caster
// casts from one thread at a time.
class RayCaster {
 public:
  // Mirrors every body of `world` except those named in `excluded` (the
  // robot carrying the sensors).
  RayCaster(const World& world, const std::vector<std::string>& excluded);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Moves the dynamic bodies to their current poses in `world` (the same
  // World the caster was built from), as every cast after it sees them.
  void sync(const World& world);

  RayHit cast(const Ray& ray);
  // Casts rays[i] into hits[i], using up to `threads` threads.
  void cast(std::span<const Ray> rays, std::span<RayHit> hits, int threads = 1);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
