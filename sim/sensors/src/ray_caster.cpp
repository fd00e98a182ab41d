#include "sim/ray_caster.h"

#include "sim/embree_ray.h"
#include "sim/tessellation.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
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

struct Instance {
  RTCGeometry geometry = nullptr;  // the instance in the top scene
  RTCScene scene = nullptr;        // what it instances
  int body = -1;                   // world body index (-1: the static scene)
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // instance to world, for normals
  Eigen::Matrix4f transform = Eigen::Matrix4f::Zero();      // as last given to Embree (instance to world)
  bool awake = true;                                        // at the last sync
  SceneShapes shapes;
};

Eigen::Matrix4f to_matrix(const Eigen::Isometry3d& t) { return t.matrix().cast<float>(); }

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  std::vector<std::unique_ptr<Instance>> instances;  // by instID in the top scene
  std::vector<std::size_t> dynamic;                  // instances that follow a moving body
  std::map<std::vector<std::uint32_t>, RTCScene> shared_scenes;  // body scenes by their triangles' bits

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
  static void commit(RTCScene scene) {
    tbb::task_arena one(1);
    one.execute([scene] { rtcCommitScene(scene); });
  }

  void attach(Instance* inst, const Eigen::Isometry3d& pose) {
    inst->geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst->geometry, inst->scene);
    set_pose(inst, pose);
    const unsigned id = rtcAttachGeometry(top, inst->geometry);
    rtcReleaseGeometry(inst->geometry);
    if (id + 1 != instances.size()) throw std::logic_error("RayCaster: unexpected instance id");
  }

  // Whether the pose changed what Embree holds: a resting body (Bullet keeps
  // it asleep, its transform exactly still) costs no commit.
  static bool set_pose(Instance* inst, const Eigen::Isometry3d& pose) {
    const Eigen::Matrix4f m = to_matrix(pose);
    if (m == inst->transform) return false;
    inst->transform = m;
    rtcSetGeometryTransform(inst->geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, m.data());
    rtcCommitGeometry(inst->geometry);
    inst->rotation = m.topLeftCorner<3, 3>();
    return true;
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
  Impl::commit(statics->scene);
  s.attach(statics, Eigen::Isometry3d::Identity());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyView& body = bodies[b];
    if (std::find(excluded.begin(), excluded.end(), body.name) != excluded.end() || body.is_static || body.shapes.empty()) continue;
    Instance* inst = s.add_instance(static_cast<int>(b), s.body_scene(body.shapes));
    for (const auto& g : body.shapes) Impl::add_shape_info(&inst->shapes, g, static_cast<int>(b));
    s.attach(inst, body.pose);
    s.dynamic.push_back(s.instances.size() - 1);
  }
  Impl::commit(s.top);
}

RayCaster::~RayCaster() = default;

void RayCaster::sync(const World& world) {
  bool moved = false;
  for (std::size_t i : impl_->dynamic) {
    Instance* inst = impl_->instances[i].get();
    const auto body = static_cast<std::size_t>(inst->body);
    // Asleep now and at the last sync: it has not moved since (whatever
    // moves a body wakes it), so its pose is not even read. Asleep now but
    // awake then: its last step's pose is still to take.
    const bool awake = world.body_awake(body);
    if (!awake && !inst->awake) continue;
    inst->awake = awake;
    moved = Impl::set_pose(inst, world.body_pose(body)) || moved;
  }
  // Nothing moved: the top scene Embree built is the one these poses give
  // (builds are deterministic, commit()), so the rebuild is skipped.
  if (moved) Impl::commit(impl_->top);
}

RayHit RayCaster::cast(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = make_rayhit(ray);
  rtcIntersect1(impl_->top, &context, &rh);
  RayHit out;
  impl_->fill(&out, rh);
  return out;
}

void RayCaster::cast(std::span<const Ray> rays, std::span<RayHit> hits, int threads) const {
  if (hits.size() < rays.size()) throw std::invalid_argument("RayCaster::cast: fewer hits than rays");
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
