#include "sim/ray_caster.h"

#include "sim/embree_ray.h"
#include "sim/tessellation.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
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

  ~Impl() {
    for (auto& inst : instances) {
      if (inst->scene) rtcReleaseScene(inst->scene);
    }
    if (top) rtcReleaseScene(top);
    if (device) rtcReleaseDevice(device);
  }

  void add_shape(RTCScene scene, SceneShapes* shapes, const PlacedGeometry& g, const Eigen::Isometry3d& to_scene, int body) {
    const Eigen::Isometry3d pose = to_scene * g.pose;
    const Triangles triangles = tessellate(*g.geometry);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                           triangles.vertices.size()));
    for (std::size_t i = 0; i < triangles.vertices.size(); ++i) {
      const Eigen::Vector3f v = (pose * triangles.vertices[i].cast<double>()).cast<float>();
      vb[3 * i] = v.x(), vb[3 * i + 1] = v.y(), vb[3 * i + 2] = v.z();
    }
    auto* ib = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(std::uint32_t), triangles.indices.size()));
    for (std::size_t i = 0; i < triangles.indices.size(); ++i) {
      ib[3 * i] = triangles.indices[i][0], ib[3 * i + 1] = triangles.indices[i][1], ib[3 * i + 2] = triangles.indices[i][2];
    }
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    if (id != shapes->materials.size()) throw std::logic_error("RayCaster: unexpected geometry id");
    shapes->materials.push_back(g.material);
    shapes->bodies.push_back(body);
  }

  Instance* add_instance(int body) {
    auto inst = std::make_unique<Instance>();
    inst->body = body;
    inst->scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(inst->scene, RTC_BUILD_QUALITY_HIGH);
    instances.push_back(std::move(inst));
    return instances.back().get();
  }

  // Embree builds on the calling TBB arena: one thread keeps builds identical.
  static void commit(RTCScene scene) {
    tbb::task_arena one(1);
    one.execute([scene] { rtcCommitScene(scene); });
  }

  void attach(Instance* inst, const Eigen::Isometry3d& pose) {
    commit(inst->scene);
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
  Instance* statics = s.add_instance(-1);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyView& body = bodies[b];
    if (std::find(excluded.begin(), excluded.end(), body.name) != excluded.end() || !body.is_static) continue;
    for (const auto& g : body.shapes) s.add_shape(statics->scene, &statics->shapes, g, body.pose, static_cast<int>(b));
  }
  s.attach(statics, Eigen::Isometry3d::Identity());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyView& body = bodies[b];
    if (std::find(excluded.begin(), excluded.end(), body.name) != excluded.end() || body.is_static || body.shapes.empty()) continue;
    Instance* inst = s.add_instance(static_cast<int>(b));
    for (const auto& g : body.shapes) s.add_shape(inst->scene, &inst->shapes, g, Eigen::Isometry3d::Identity(), static_cast<int>(b));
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
