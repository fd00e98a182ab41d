#include "sim/ray_caster.h"

#include "sim/embree_ray.h"
#include "sim/tessellation.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <map>
#include <cmath>
#include <stdexcept>

namespace sim {
namespace {

// Geometry of one scene: what each geomID is.
struct SceneShapes {
  std::vector<const Material*> materials;  // per geomID
  std::vector<int> bodies;                 // per geomID (static scene mixes bodies)
};

// An axis-aligned box in the world (m).
struct Bounds {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(-std::numeric_limits<float>::infinity());
};

struct Instance {
  RTCGeometry geometry = nullptr;  // the instance in the top scene
  RTCScene scene = nullptr;        // what it instances
  int body = -1;                   // world body index (-1: the static scene)
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // instance to world, for normals
  Eigen::Matrix4f transform = Eigen::Matrix4f::Zero();      // as last given to Embree (instance to world)
  Bounds bounds;                                            // its world box there
  bool pending = false;                                     // moved since: `next` is not in Embree yet
  Eigen::Matrix4f next = Eigen::Matrix4f::Zero();
  Bounds next_bounds;
  bool awake = true;                                        // at the last sync
  SceneShapes shapes;
};

Eigen::Matrix4f to_matrix(const Eigen::Isometry3d& t) { return t.matrix().cast<float>(); }

// The world box of `scene` (its own frame) placed by `m`, padded by 1 mm for
// the float rounding of the transform and of Embree's own bounds.
Bounds placed_bounds(RTCScene scene, const Eigen::Matrix4f& m) {
  RTCBounds b;
  rtcGetSceneBounds(scene, &b);
  Bounds out;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector4f p((corner & 1) ? b.upper_x : b.lower_x, (corner & 2) ? b.upper_y : b.lower_y,
                            (corner & 4) ? b.upper_z : b.lower_z, 1.0f);
    const Eigen::Vector3f w = (m * p).head<3>();
    out.lo = out.lo.cwiseMin(w);
    out.hi = out.hi.cwiseMax(w);
  }
  out.lo.array() -= 1e-3f;
  out.hi.array() += 1e-3f;
  return out;
}

// Whether the ray's segment can meet the box (slabs; conservative).
bool meets(const Ray& r, const Bounds& b) {
  float t0 = 0.0f, t1 = r.max_range_m;
  for (int a = 0; a < 3; ++a) {
    const float o = r.origin[a], d = r.direction[a];
    if (d == 0.0f) {
      if (o < b.lo[a] || o > b.hi[a]) return false;
      continue;
    }
    float near = (b.lo[a] - o) / d, far = (b.hi[a] - o) / d;
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<std::unique_ptr<Instance>> instances;  // by instID in the top scene
  std::vector<std::size_t> dynamic;                  // instances that follow a moving body
  std::map<std::vector<std::uint32_t>, RTCScene> shared_scenes;  // body scenes by their triangles' bits
  std::vector<Instance*> pending;                    // moved, not yet given to Embree

  ~Impl() {
    for (auto& inst : instances) {
      if (inst->scene) rtcReleaseScene(inst->scene);
    }
    if (top) rtcReleaseScene(top);
    if (device) rtcReleaseDevice(device);
  }

  // A shape's triangles in its scene's frame.
  struct PosedTriangles {
    std::vector<float> xyz;             // 3 per vertex (m)
    std::vector<std::uint32_t> indices; // 3 per triangle
  };
  static PosedTriangles posed(const PlacedGeometry& g, const Eigen::Isometry3d& to_scene) {
    const Eigen::Isometry3d pose = to_scene * g.pose;
    const Triangles triangles = tessellate(*g.geometry);
    PosedTriangles out;
    out.xyz.reserve(3 * triangles.vertices.size());
    for (const auto& vertex : triangles.vertices) {
      const Eigen::Vector3f v = (pose * vertex.cast<double>()).cast<float>();
      out.xyz.insert(out.xyz.end(), {v.x(), v.y(), v.z()});
    }
    out.indices.reserve(3 * triangles.indices.size());
    for (const auto& t : triangles.indices) out.indices.insert(out.indices.end(), {t[0], t[1], t[2]});
    return out;
  }

  void add_geometry(RTCScene scene, const PosedTriangles& t) {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                           t.xyz.size() / 3));
    std::copy(t.xyz.begin(), t.xyz.end(), vb);
    auto* ib = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(std::uint32_t), t.indices.size() / 3));
    std::copy(t.indices.begin(), t.indices.end(), ib);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
  }

  static void add_shape_info(SceneShapes* shapes, const PlacedGeometry& g, int body) {
    shapes->materials.push_back(g.material);
    shapes->bodies.push_back(body);
  }

  void add_shape(RTCScene scene, SceneShapes* shapes, const PlacedGeometry& g, const Eigen::Isometry3d& to_scene, int body) {
    add_geometry(scene, posed(g, to_scene));
    add_shape_info(shapes, g, body);
  }

  // A dynamic body's scene, shared by every body of the same shapes (a shelf
  // of identical cans is one BVH, instanced): each was a BVH build of its
  // own, about 0.25 ms a can. Same triangles, bit for bit, so the same BVH
  // and the same hits as a scene of its own.
  RTCScene body_scene(const std::vector<PlacedGeometry>& shapes) {
    std::vector<PosedTriangles> parts;
    std::vector<std::uint32_t> key;
    for (const auto& g : shapes) {
      parts.push_back(posed(g, Eigen::Isometry3d::Identity()));
      const PosedTriangles& t = parts.back();
      key.push_back(static_cast<std::uint32_t>(t.xyz.size()));
      for (const float f : t.xyz) key.push_back(std::bit_cast<std::uint32_t>(f));
      key.push_back(static_cast<std::uint32_t>(t.indices.size()));
      key.insert(key.end(), t.indices.begin(), t.indices.end());
    }
    if (const auto it = shared_scenes.find(key); it != shared_scenes.end()) {
      rtcRetainScene(it->second);
      return it->second;
    }
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    for (const auto& t : parts) add_geometry(scene, t);
    commit(scene);
    shared_scenes.emplace(std::move(key), scene);
    return scene;
  }

  Instance* add_instance(int body, RTCScene scene) {
    auto inst = std::make_unique<Instance>();
    inst->body = body;
    inst->scene = scene;
    instances.push_back(std::move(inst));
    return instances.back().get();
  }

  // Embree builds on the calling TBB arena: one thread keeps builds identical.
  // One arena for every build: a moving body rebuilds the top scene each
  // step, and making and tearing down an arena each time was a third of
  // that rebuild (perf of cans_crossing_the_path).
  tbb::task_arena one_thread{1};
  void commit(RTCScene scene) {
    one_thread.execute([scene] { rtcCommitScene(scene); });
  }

  void attach(Instance* inst, const Eigen::Isometry3d& pose) {
    inst->geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst->geometry, inst->scene);
    give(inst, to_matrix(pose));
    const unsigned id = rtcAttachGeometry(top, inst->geometry);
    rtcReleaseGeometry(inst->geometry);
    if (id + 1 != instances.size()) throw std::logic_error("RayCaster: unexpected instance id");
  }

  // Embree's copy of the instance's transform.
  static void give(Instance* inst, const Eigen::Matrix4f& m) {
    inst->transform = m;
    inst->bounds = placed_bounds(inst->scene, m);
    rtcSetGeometryTransform(inst->geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, m.data());
    rtcCommitGeometry(inst->geometry);
    inst->rotation = m.topLeftCorner<3, 3>();
  }

  // The body's pose now, held back from Embree until a ray may need it
  // (apply_pending): a resting body (Bullet keeps it asleep, its transform
  // exactly still) is never pending.
  void record_pose(Instance* inst, const Eigen::Isometry3d& pose) {
    const Eigen::Matrix4f m = to_matrix(pose);
    if (m == (inst->pending ? inst->next : inst->transform)) return;
    if (!inst->pending) pending.push_back(inst);
    inst->pending = true;
    inst->next = m;
    inst->next_bounds = placed_bounds(inst->scene, m);
  }

  // Whether a ray could tell the held-back poses from Embree's: it meets a
  // pending body's box where Embree has it or where it is now. One that
  // meets neither hits the same surface either way (the static scene and
  // the other bodies are as they were), so it needs no rebuild.
  bool needs_pending(const Ray& r) const {
    for (const Instance* inst : pending) {
      if (meets(r, inst->bounds) || meets(r, inst->next_bounds)) return true;
    }
    return false;
  }

  // Every held-back pose into Embree, and the top scene rebuilt once.
  void apply_pending() {
    if (pending.empty()) return;
    for (Instance* inst : pending) {
      give(inst, inst->next);
      inst->pending = false;
    }
    pending.clear();
    commit(top);
  }

  void fill(RayHit* out, const RTCRayHit& rh) const {
    *out = RayHit{};
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
    const Instance& inst = *instances[rh.hit.instID[0]];
    out->range_m = rh.ray.tfar;
    out->material = inst.shapes.materials[rh.hit.geomID];
    out->body = inst.shapes.bodies[rh.hit.geomID];
    Eigen::Vector3f n = inst.rotation * Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const float norm = n.norm();
    n = norm > 0.0f ? Eigen::Vector3f(n / norm) : Eigen::Vector3f::UnitZ();
    if (n.dot(Eigen::Vector3f(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z)) > 0.0f) n = -n;
    out->normal = n;
  }
};

RayCaster::RayCaster(const World& world, const std::vector<std::string>& excluded) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  // Not "threads=1": Embree would turn that into a process-wide TBB cap and
  // the parallel casts below would run on one thread. Builds run in a
  // one-thread arena instead (commit()), so the BVH, and tie-breaking between
  // coincident surfaces, is the same on every run.
  s.device = rtcNewDevice(nullptr);
  if (s.device == nullptr) throw std::runtime_error("RayCaster: Embree device creation failed");
  s.top = rtcNewScene(s.device);
  const auto bodies = world.bodies();
  RTCScene static_scene = rtcNewScene(s.device);
  rtcSetSceneBuildQuality(static_scene, RTC_BUILD_QUALITY_HIGH);
  Instance* statics = s.add_instance(-1, static_scene);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyView& body = bodies[b];
    if (std::find(excluded.begin(), excluded.end(), body.name) != excluded.end() || !body.is_static) continue;
    for (const auto& g : body.shapes) s.add_shape(statics->scene, &statics->shapes, g, body.pose, static_cast<int>(b));
  }
  s.commit(statics->scene);
  s.attach(statics, Eigen::Isometry3d::Identity());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyView& body = bodies[b];
    if (std::find(excluded.begin(), excluded.end(), body.name) != excluded.end() || body.is_static || body.shapes.empty()) continue;
    Instance* inst = s.add_instance(static_cast<int>(b), s.body_scene(body.shapes));
    for (const auto& g : body.shapes) Impl::add_shape_info(&inst->shapes, g, static_cast<int>(b));
    s.attach(inst, body.pose);
    s.dynamic.push_back(s.instances.size() - 1);
  }
  s.commit(s.top);
}

RayCaster::~RayCaster() = default;

void RayCaster::sync(const World& world) {
  for (std::size_t i : impl_->dynamic) {
    Instance* inst = impl_->instances[i].get();
    const auto body = static_cast<std::size_t>(inst->body);
    // Asleep now and at the last sync: it has not moved since (whatever
    // moves a body wakes it), so its pose is not even read. Asleep now but
    // awake then: its last step's pose is still to take.
    const bool awake = world.body_awake(body);
    if (!awake && !inst->awake) continue;
    inst->awake = awake;
    impl_->record_pose(inst, world.body_pose(body));
  }
}

RayHit RayCaster::cast(const Ray& ray) {
  // A moving body rebuilt Embree's top scene at every step, a third of the
  // laser's time with one can rolling (callgrind of cans_crossing_the_path);
  // a step's few beams seldom pass near it.
  if (!impl_->pending.empty() && impl_->needs_pending(ray)) impl_->apply_pending();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = make_rayhit(ray);
  rtcIntersect1(impl_->top, &context, &rh);
  RayHit out;
  impl_->fill(&out, rh);
  return out;
}

void RayCaster::cast(std::span<const Ray> rays, std::span<RayHit> hits, int threads) {
  if (hits.size() < rays.size()) throw std::invalid_argument("RayCaster::cast: fewer hits than rays");
  impl_->apply_pending();  // a camera's rays cover its whole view
  constexpr std::size_t kChunk = 256;  // rays per Embree stream call
  const std::size_t chunks = (rays.size() + kChunk - 1) / kChunk;
  const auto run_chunks = [&](std::size_t begin, std::size_t end) {
    std::array<RTCRayHit, kChunk> buffer;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t c = begin; c < end; ++c) {
      const std::size_t first = c * kChunk, count = std::min(kChunk, rays.size() - first);
      for (std::size_t i = 0; i < count; ++i) buffer[i] = make_rayhit(rays[first + i]);
      rtcIntersect1M(impl_->top, &context, buffer.data(), static_cast<unsigned>(count), sizeof(RTCRayHit));
      for (std::size_t i = 0; i < count; ++i) impl_->fill(&hits[first + i], buffer[i]);
    }
  };
  if (threads <= 1 || chunks < 2) {
    run_chunks(0, chunks);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks), [&](const auto& r) { run_chunks(r.begin(), r.end()); });
  });
}

}  // namespace sim
