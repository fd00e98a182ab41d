// Off-screen rendering speed: a 640 x 480 snapshot of the kitchen from the
// chase camera with every kind of overlay (a scan's worth of classified
// laser points, both virtual maps, a costmap, paths, boxes and the goal),
// on one core: LP_NUM_THREADS=0 makes llvmpipe rasterize on the calling
// thread (set before the first context, as llvmpipe reads it then).
// Baselines measured in the same run:
//   NoOverlays  the same frame without overlays (the overlays' cost)
//   IdPass      the object-ID pass of the same view
//   WritePng    the overlay frame plus writing its PNG (the snapshot as a file)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>

#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/package_resolver.h"
#include "sim/robot_model.h"
#include "sim/tessellation.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace {

const std::filesystem::path kSource = NODSIM_SOURCE_DIR;
constexpr int kWidth = 640, kHeight = 480;

struct Kitchen {
  sim::WorldModel world;
  sim::RobotModel robot;
  std::unique_ptr<sim::World> sim_world;
  render::Overlays overlays;
};

// About what the stack holds mid-run: 4 nodding scans of 181 beams, two
// maps of 181 points, a 4 x 4 m costmap at 5 cm, a planned and a driven path.
render::Overlays busy_overlays(const Eigen::Vector3d& robot) {
  render::Overlays o;
  for (int scan = 0; scan < 4; ++scan) {
    for (int b = 0; b < 181; ++b) {
      const double a = (b - 90) * std::numbers::pi / 180.0;
      const double r = 0.8 + 0.5 * scan + 0.2 * std::sin(3 * a);
      const auto c = static_cast<render::PointClass>((b / 20 + scan) % 3);
      o.laser_points.push_back({robot + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.05 * scan), c});
    }
  }
  for (int m = 0; m < 2; ++m) {
    render::PointSet set;
    set.colour = m == 0 ? render::Rgba{1.0f, 0.55f, 0.0f, 1.0f} : render::Rgba{0.55f, 0.35f, 1.0f, 1.0f};
    for (int b = 0; b < 181; ++b) {
      const double a = (b - 90) * std::numbers::pi / 180.0;
      set.points.push_back(robot + (1.5 + m) * Eigen::Vector3d(std::cos(a), std::sin(a), 0.1));
    }
    o.point_sets.push_back(set);
  }
  render::Grid2D cost;
  cost.origin_m = robot.head<2>() - Eigen::Vector2d(2.0, 2.0);
  cost.resolution_m = 0.05;
  cost.width = cost.height = 80;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 80; ++x) cost.cost.push_back(static_cast<float>((x * 7 + y * 3) % 11) / 10.0f);
  }
  o.grids.push_back(cost);
  render::Polyline planned, driven;
  planned.colour = {0.2f, 1.0f, 1.0f, 1.0f};
  for (int i = 0; i < 60; ++i) {
    planned.points.push_back(robot + Eigen::Vector3d(0.05 * i, 0.3 * std::sin(0.1 * i), 0.02));
    driven.points.push_back(robot + Eigen::Vector3d(-0.05 * i, 0.02 * i, 0.02));
  }
  o.polylines = {planned, driven};
  o.boxes.push_back({Eigen::Vector3d(0.95, -1.05, 0.0), Eigen::Vector3d(1.05, -0.95, 0.12)});
  o.boxes.push_back({Eigen::Vector3d(0.45, 1.15, 0.0), Eigen::Vector3d(0.55, 1.25, 0.12)});
  o.goal = render::GoalPose{1.8, -0.4, 0.3};
  return o;
}

Kitchen& kitchen() {
  static Kitchen k = [] {
    const sim::PackageResolver resolver({kSource / "robots", kSource / "worlds"});
    Kitchen out{sim::load_world(kSource / "worlds/kitchen.yaml", resolver),
                sim::load_robot(kSource / "robots/pioneer3dx/robot.yaml", resolver), nullptr, {}};
    return out;
  }();
  if (!k.sim_world) {
    k.sim_world = std::make_unique<sim::World>(k.world, &k.robot, sim::RobotPlacement{{-0.8, 0.3, -0.3}, 0.0});
    k.overlays = busy_overlays(k.sim_world->robot_state().pose.translation());
  }
  return k;
}

render::Renderer& renderer() {
  static render::Renderer r(kWidth, kHeight);
  return r;
}

void BM_Render_Kitchen640x480_Overlays(benchmark::State& state) {
  Kitchen& k = kitchen();
  const render::CameraSpec camera = render::resolve_camera("chase", *k.sim_world);
  renderer().render(*k.sim_world, camera, k.overlays);  // JIT-compiles llvmpipe's shaders once
  for (auto _ : state) benchmark::DoNotOptimize(renderer().render(*k.sim_world, camera, k.overlays));
  state.counters["laser_points"] = static_cast<double>(k.overlays.laser_points.size());
}

void BM_Render_Kitchen640x480_NoOverlays(benchmark::State& state) {
  Kitchen& k = kitchen();
  const render::CameraSpec camera = render::resolve_camera("chase", *k.sim_world);
  renderer().render(*k.sim_world, camera);
  for (auto _ : state) benchmark::DoNotOptimize(renderer().render(*k.sim_world, camera));
  double triangles = 0;
  for (const auto& v : k.sim_world->visuals()) triangles += static_cast<double>(sim::tessellate(*v.geometry).indices.size());
  state.counters["triangles"] = triangles;
}

void BM_Render_Kitchen640x480_IdPass(benchmark::State& state) {
  Kitchen& k = kitchen();
  const render::CameraSpec camera = render::resolve_camera("chase", *k.sim_world);
  renderer().render_ids(*k.sim_world, camera);
  for (auto _ : state) benchmark::DoNotOptimize(renderer().render_ids(*k.sim_world, camera));
}

void BM_Render_Kitchen640x480_Overlays_WritePng(benchmark::State& state) {
  Kitchen& k = kitchen();
  const render::CameraSpec camera = render::resolve_camera("chase", *k.sim_world);
  const auto file = std::filesystem::temp_directory_path() / "nodsim_bench_render.png";
  for (auto _ : state) render::write_png(renderer().render(*k.sim_world, camera, k.overlays), file);
  state.counters["png_bytes"] = static_cast<double>(std::filesystem::file_size(file));
  std::filesystem::remove(file);
}

BENCHMARK(BM_Render_Kitchen640x480_NoOverlays)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Render_Kitchen640x480_Overlays)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Render_Kitchen640x480_IdPass)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Render_Kitchen640x480_Overlays_WritePng)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// Collects each run's time per frame so the ratios can be printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) ms_per_frame[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ms_per_frame;
};

}  // namespace

int main(int argc, char** argv) {
  // One core, as the figure is quoted: llvmpipe reads this when it makes its
  // first context, so before any Renderer exists. An explicit setting wins.
  setenv("LP_NUM_THREADS", "0", 0);
  benchmark::Initialize(&argc, argv);
  std::cout << "GL renderer: " << renderer().gl_renderer() << ", LP_NUM_THREADS=" << std::getenv("LP_NUM_THREADS") << "\n";
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.ms_per_frame;
  const auto ratio = [&](const char* a, const char* b) {
    if (!t.count(a) || !t.count(b)) return;
    std::cout << "ratio " << a << " / " << b << " = " << t.at(a) / t.at(b) << " (time per frame)\n";
  };
  ratio("BM_Render_Kitchen640x480_Overlays/min_time:1.000", "BM_Render_Kitchen640x480_NoOverlays/min_time:1.000");
  ratio("BM_Render_Kitchen640x480_Overlays/min_time:1.000", "BM_Render_Kitchen640x480_IdPass/min_time:1.000");
  ratio("BM_Render_Kitchen640x480_Overlays_WritePng/min_time:1.000", "BM_Render_Kitchen640x480_Overlays/min_time:1.000");
  benchmark::Shutdown();
  return 0;
}
