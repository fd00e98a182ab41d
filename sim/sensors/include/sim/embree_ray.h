#pragma once
// One Embree ray query from a nodsim Ray: shared by the RayCaster and the
// flat-Embree baseline in bench/bench_raycast.cpp, so both measure the same
// query. Include only where Embree is linked.
#include <embree3/rtcore.h>

#include "sim/ray_caster.h"

namespace sim {

// A ray from origin along the unit direction up to max_range_m, no hit yet.
inline RTCRayHit make_rayhit(const Ray& r) {
  RTCRayHit rh;
  rh.ray.org_x = r.origin.x(), rh.ray.org_y = r.origin.y(), rh.ray.org_z = r.origin.z();
  rh.ray.dir_x = r.direction.x(), rh.ray.dir_y = r.direction.y(), rh.ray.dir_z = r.direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = r.max_range_m;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace sim
