// Ray casting speed: one fixed set of rays in the kitchen (three nodding-laser
// sweeps and one camera frame) cast, in the same run, through
//   nodsim's RayCaster (batch API, 1 and 2 threads),
//   plain Bullet rayTest over the same triangles (BulletTriangleReference),
//   Bullet rayTest on its convex primitives (World::bullet_ray_test),
//   Embree rtcIntersect1 one ray at a time over a flat scene of the same triangles,
//   MuJoCo mj_ray over the same shapes as MuJoCo primitives.
// Before timing, every baseline's ranges are compared with nodsim's.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <mujoco/mujoco.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <unistd.h>

#include "sim/bullet_triangle_reference.h"
#include "sim/embree_ray.h"
#include "sim/package_resolver.h"
#include "sim/ray_caster.h"
#include "sim/tessellation.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace {

const std::filesystem::path kSource = NODSIM_SOURCE_DIR;
constexpr float kMaxRange = 8.0f;  // (m), lasers and camera alike
constexpr float kMiss = std::numeric_limits<float>::infinity();
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// ---- The ray set ----------------------------------------------------------

// 181 beams at 1 degree over 180 degrees, the scan plane pitched from -30 to
// +40 degrees every 2 (positive pitch tilts it down, as laser_tilt_joint),
// the scanner facing +x.
void add_laser_sweep(std::vector<sim::Ray>* rays, const Eigen::Vector3d& origin) {
  for (int pitch = -30; pitch <= 40; pitch += 2) {
    const double p = pitch * kDeg;
    for (int beam = -90; beam <= 90; ++beam) {
      const double a = beam * kDeg;
      const Eigen::Vector3d d(std::cos(p) * std::cos(a), std::sin(a), -std::sin(p) * std::cos(a));
      rays->push_back({origin.cast<float>(), d.normalized().cast<float>(), kMaxRange});
    }
  }
}

// A pinhole camera looking +x (y left, z up), one ray through each pixel centre.
void add_camera(std::vector<sim::Ray>* rays, const Eigen::Vector3d& origin, int width, int height, double hfov_rad) {
  const double f = 0.5 * width / std::tan(0.5 * hfov_rad);  // (pixels)
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d d(f, 0.5 * width - (u + 0.5), 0.5 * height - (v + 0.5));
      rays->push_back({origin.cast<float>(), d.normalized().cast<float>(), kMaxRange});
    }
  }
}

std::vector<sim::Ray> make_rays() {
  std::vector<sim::Ray> rays;
  add_laser_sweep(&rays, {0.5, 0.0, 0.357});
  add_laser_sweep(&rays, {1.6, 0.4, 0.357});
  add_laser_sweep(&rays, {-1.0, 0.8, 0.52});
  add_camera(&rays, {-1.0, 0.0, 0.52}, 320, 240, 60.0 * kDeg);
  return rays;
}

// ---- Embree baseline: one flat scene, world-frame triangles ----------------

// An Embree device made with "threads=1" caps TBB at one thread for the whole
// process while it lives, so this baseline is built only where it is used:
// it must not hold down BM_Nodsim_2Threads.
class EmbreeFlat {
 public:
  explicit EmbreeFlat(const sim::World& world) {
    device_ = rtcNewDevice("threads=1");
    if (device_ == nullptr) throw std::runtime_error("bench_raycast: Embree device creation failed");
    scene_ = rtcNewScene(device_);
    // The caster's own scenes are built at HIGH quality: match it, so the
    // comparison is about how the rays are cast, not about the BVH.
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (const auto& body : world.bodies()) {
      for (const auto& shape : body.shapes) add(sim::tessellate(*shape.geometry), body.pose * shape.pose);
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("bench_raycast: Embree scene build failed");
  }
  ~EmbreeFlat() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeFlat(const EmbreeFlat&) = delete;
  EmbreeFlat& operator=(const EmbreeFlat&) = delete;

  float cast(const sim::Ray& r, RTCIntersectContext* context) const {
    RTCRayHit rh = sim::make_rayhit(r);
    rtcIntersect1(scene_, context, &rh);
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kMiss : rh.ray.tfar;
  }

 private:
  void add(const sim::Triangles& t, const Eigen::Isometry3d& pose) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), t.vertices.size()));
    for (std::size_t i = 0; i < t.vertices.size(); ++i) {
      const Eigen::Vector3f v = (pose * t.vertices[i].cast<double>()).cast<float>();
      vb[3 * i] = v.x(), vb[3 * i + 1] = v.y(), vb[3 * i + 2] = v.z();
    }
    auto* ib = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(std::uint32_t), t.indices.size()));
    for (std::size_t i = 0; i < t.indices.size(); ++i) {
      for (std::size_t k = 0; k < 3; ++k) ib[3 * i + k] = t.indices[i][k];
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
  }

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// ---- MuJoCo baseline: the shapes as MuJoCo primitives ----------------------

// The rays see a snapshot, so every shape becomes a static worldbody geom at
// its world pose; contype/conaffinity 0 keep mj_forward from colliding them.
std::string mjcf(const sim::World& world, int* skipped_meshes) {
  std::ostringstream xml;
  xml << std::setprecision(17);
  xml << "<mujoco model=\"bench_raycast\">\n  <worldbody>\n";
  *skipped_meshes = 0;
  for (const auto& body : world.bodies()) {
    for (const auto& shape : body.shapes) {
      const Eigen::Isometry3d pose = body.pose * shape.pose;
      std::ostringstream type_size;
      type_size << std::setprecision(17);
      if (const auto* box = std::get_if<sim::Box>(shape.geometry)) {
        const Eigen::Vector3d h = 0.5 * box->size;
        type_size << "type=\"box\" size=\"" << h.x() << ' ' << h.y() << ' ' << h.z() << '"';
      } else if (const auto* cyl = std::get_if<sim::Cylinder>(shape.geometry)) {
        type_size << "type=\"cylinder\" size=\"" << cyl->radius << ' ' << 0.5 * cyl->length << '"';
      } else if (const auto* sph = std::get_if<sim::Sphere>(shape.geometry)) {
        type_size << "type=\"sphere\" size=\"" << sph->radius << '"';
      } else {
        // Meshes would need an <asset> per mesh; the kitchen has none, so
        // they are only counted (and reported) here.
        ++*skipped_meshes;
        continue;
      }
      const Eigen::Vector3d p = pose.translation();
      const Eigen::Quaterniond q(pose.rotation());
      xml << "    <geom name=\"" << body.name << '_' << &shape - body.shapes.data() << "\" " << type_size.str()
          << " pos=\"" << p.x() << ' ' << p.y() << ' ' << p.z() << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y()
          << ' ' << q.z() << "\" contype=\"0\" conaffinity=\"0\"/>\n";
    }
  }
  xml << "  </worldbody>\n</mujoco>\n";
  return xml.str();
}

class MuJoCoScene {
 public:
  explicit MuJoCoScene(const sim::World& world) {
    // mj_loadXML reads a file only.
    const auto path = std::filesystem::temp_directory_path() / ("nodsim_bench_raycast_" + std::to_string(getpid()) + ".xml");
    std::ofstream(path) << mjcf(world, &skipped_meshes);
    std::array<char, 1000> error{};
    model_ = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
    std::filesystem::remove(path);
    if (model_ == nullptr) throw std::runtime_error(std::string("bench_raycast: mj_loadXML failed: ") + error.data());
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);  // geom_xpos, geom_xmat
  }
  ~MuJoCoScene() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  MuJoCoScene(const MuJoCoScene&) = delete;
  MuJoCoScene& operator=(const MuJoCoScene&) = delete;

  float cast(const sim::Ray& r) const {
    const mjtNum pnt[3] = {r.origin.x(), r.origin.y(), r.origin.z()};
    const mjtNum vec[3] = {r.direction.x(), r.direction.y(), r.direction.z()};
    int geom = -1;
    const mjtNum d = mj_ray(model_, data_, pnt, vec, nullptr, 1, -1, &geom);  // along a unit vec: metres
    return d < 0.0 || d > static_cast<mjtNum>(r.max_range_m) ? kMiss : static_cast<float>(d);
  }
  int geoms() const { return model_->ngeom; }

  int skipped_meshes = 0;

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

// ---- Everything, built once ----------------------------------------------

sim::WorldModel load_kitchen() {
  const sim::PackageResolver resolver({kSource / "robots", kSource / "worlds"});
  return sim::load_world(kSource / "worlds" / "kitchen.yaml", resolver);
}

struct Fixture {
  sim::WorldModel model = load_kitchen();
  sim::World world{model, nullptr, {}};
  mutable sim::RayCaster caster{world, {}};  // casting may hand moved bodies to Embree (none move here)
  sim::BulletTriangleReference bullet_triangles{world, {}};
  MuJoCoScene mujoco{world};
  std::vector<sim::Ray> rays = make_rays();
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

float bullet_range(const sim::BulletRayHit& h) { return h.hit ? static_cast<float>(h.range_m) : kMiss; }

// Each baseline's ranges for the whole set (kMiss where nothing is hit).
std::vector<float> nodsim_ranges(const Fixture& f) {
  std::vector<sim::RayHit> hits(f.rays.size());
  f.caster.cast(f.rays, hits, 1);
  std::vector<float> out;
  for (const auto& h : hits) out.push_back(h.hit() ? h.range_m : kMiss);
  return out;
}
template <typename Cast>
std::vector<float> ranges(const Fixture& f, Cast cast) {
  std::vector<float> out;
  for (const auto& r : f.rays) out.push_back(cast(r));
  return out;
}
std::vector<float> bullet_triangle_ranges(const Fixture& f) {
  return ranges(f, [&](const sim::Ray& r) {
    return bullet_range(f.bullet_triangles.ray_test(r.origin.cast<double>(), r.direction.cast<double>(), r.max_range_m));
  });
}
std::vector<float> bullet_primitive_ranges(const Fixture& f) {
  return ranges(f, [&](const sim::Ray& r) {
    return bullet_range(f.world.bullet_ray_test(r.origin.cast<double>(), r.direction.cast<double>(), r.max_range_m));
  });
}
std::vector<float> embree_ranges(const Fixture& f) {
  const EmbreeFlat embree(f.world);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  return ranges(f, [&](const sim::Ray& r) { return embree.cast(r, &context); });
}
std::vector<float> mujoco_ranges(const Fixture& f) {
  return ranges(f, [&](const sim::Ray& r) { return f.mujoco.cast(r); });
}

struct Agreement {
  double max_abs_diff_m = 0.0;  // over rays both hit
  std::size_t both_hit = 0;
  std::size_t beyond_1mm = 0;  // of those, how many differ by more than 1 mm
  std::size_t disagreements = 0;  // one hits, the other does not
};
Agreement compare(const std::vector<float>& a, const std::vector<float>& b) {
  Agreement out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool ha = std::isfinite(a[i]), hb = std::isfinite(b[i]);
    if (ha != hb) ++out.disagreements;
    if (!ha || !hb) continue;
    ++out.both_hit;
    const double diff = std::abs(static_cast<double>(a[i]) - static_cast<double>(b[i]));
    out.max_abs_diff_m = std::max(out.max_abs_diff_m, diff);
    if (diff > 1e-3) ++out.beyond_1mm;
  }
  return out;
}

// ---- Benchmarks: each iteration casts the whole set ---------------------

void report(benchmark::State& state, std::size_t rays) {
  state.counters["rays_per_second"] =
      benchmark::Counter(static_cast<double>(rays) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void nodsim_batch(benchmark::State& state, int threads) {
  const Fixture& f = fixture();
  std::vector<sim::RayHit> hits(f.rays.size());
  for (auto _ : state) {
    f.caster.cast(f.rays, hits, threads);
    benchmark::DoNotOptimize(hits.data());
    benchmark::ClobberMemory();
  }
  report(state, f.rays.size());
}
void BM_Nodsim_1Thread(benchmark::State& state) { nodsim_batch(state, 1); }
void BM_Nodsim_2Threads(benchmark::State& state) { nodsim_batch(state, 2); }

template <typename Cast>
void one_at_a_time(benchmark::State& state, Cast cast) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    float sink = 0.0f;
    for (const auto& r : f.rays) sink += cast(r);
    benchmark::DoNotOptimize(sink);
  }
  report(state, f.rays.size());
}
void BM_BulletTriangle(benchmark::State& state) {
  const Fixture& f = fixture();
  one_at_a_time(state, [&](const sim::Ray& r) {
    return bullet_range(f.bullet_triangles.ray_test(r.origin.cast<double>(), r.direction.cast<double>(), r.max_range_m));
  });
}
void BM_BulletPrimitives(benchmark::State& state) {
  const Fixture& f = fixture();
  one_at_a_time(state, [&](const sim::Ray& r) {
    return bullet_range(f.world.bullet_ray_test(r.origin.cast<double>(), r.direction.cast<double>(), r.max_range_m));
  });
}
void BM_Embree_Intersect1(benchmark::State& state) {
  const EmbreeFlat embree(fixture().world);  // built outside the timed loop
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  one_at_a_time(state, [&](const sim::Ray& r) { return embree.cast(r, &context); });
}
void BM_MuJoCo_Ray(benchmark::State& state) {
  const Fixture& f = fixture();
  one_at_a_time(state, [&](const sim::Ray& r) { return f.mujoco.cast(r); });
}

// Real time: the 2-thread run's work happens partly on TBB's threads, which
// the benchmark thread's CPU time would not count.
BENCHMARK(BM_Nodsim_1Thread)->MinTime(0.5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nodsim_2Threads)->MinTime(0.5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BulletTriangle)->MinTime(0.5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BulletPrimitives)->MinTime(0.5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Embree_Intersect1)->MinTime(0.5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MuJoCo_Ray)->MinTime(0.5)->UseRealTime()->Unit(benchmark::kMillisecond);

// Collects each benchmark's rays_per_second so the ratios can be printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // Colour only on a terminal: the table is often piped into a log.
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
      const auto it = r.counters.find("rays_per_second");
      if (it != r.counters.end()) rays_per_second[r.run_name.function_name] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> rays_per_second;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // Agreement first, outside any timing.
  const Fixture& f = fixture();
  const std::vector<float> nodsim = nodsim_ranges(f);
  const std::vector<std::pair<const char*, Agreement>> agreements = {
      {"BulletTriangle", compare(nodsim, bullet_triangle_ranges(f))},
      {"Embree rtcIntersect1", compare(nodsim, embree_ranges(f))},
      {"MuJoCo mj_ray", compare(nodsim, mujoco_ranges(f))},
      {"BulletPrimitives", compare(nodsim, bullet_primitive_ranges(f))},
  };
  // What a multi-threaded cast can get while the caster lives (its own Embree
  // device is made with "threads=1").
  const std::size_t tbb_threads = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  const auto nodsim_hits =
      static_cast<std::size_t>(std::count_if(nodsim.begin(), nodsim.end(), [](float r) { return std::isfinite(r); }));

  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::cout << "rays per set: " << f.rays.size() << " (3 laser sweeps of 36 x 181, one 320 x 240 camera), nodsim hits "
            << nodsim_hits << "; MuJoCo geoms " << f.mujoco.geoms() << ", meshes skipped " << f.mujoco.skipped_meshes
            << "; TBB threads allowed with the caster alive: " << tbb_threads << "\n";
  const auto& t = reporter.rays_per_second;
  const auto ratio = [&](const char* label, const char* a, const char* b) {
    if (!t.count(a) || !t.count(b)) return;
    std::cout << "ratio " << label << " = " << std::setprecision(3) << t.at(a) / t.at(b) << " (rays per second)\n";
  };
  ratio("nodsim(1 thread) / BulletTriangle", "BM_Nodsim_1Thread", "BM_BulletTriangle");
  ratio("nodsim(1 thread) / Embree rtcIntersect1", "BM_Nodsim_1Thread", "BM_Embree_Intersect1");
  ratio("nodsim(1 thread) / MuJoCo mj_ray", "BM_Nodsim_1Thread", "BM_MuJoCo_Ray");
  ratio("nodsim(2 threads) / nodsim(1 thread)", "BM_Nodsim_2Threads", "BM_Nodsim_1Thread");
  ratio("BulletPrimitives / BulletTriangle", "BM_BulletPrimitives", "BM_BulletTriangle");
  for (const auto& [name, a] : agreements) {
    std::cout << "nodsim vs " << name << ": max |range diff| = " << std::setprecision(3) << std::scientific
              << a.max_abs_diff_m << std::defaultfloat << " m over " << a.both_hit << " rays both hit (" << a.beyond_1mm
              << " beyond 1 mm), " << a.disagreements << " hit/miss disagreements\n";
  }
  benchmark::Shutdown();
  return 0;
}
