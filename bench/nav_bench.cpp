// Navigation benchmarks: one local-costmap update with a realistic fused
// cloud and one DWA cycle (20 x 20 samples), both on one core. Target: each
// within 2 ms (the controller runs at 10 Hz, the costmap at 5 Hz).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "nav/dwa_planner.h"
#include "nav/grid_planner.h"
#include "nav/local_costmap.h"

namespace {

const Eigen::Vector3f kSensor(0.15f, 0.0f, 0.35f);  // fused cloud origin, base_link (m)

void add_box(std::vector<Eigen::Vector3f>* cloud, double x0, double x1, double y0, double y1, double z0, double z1,
             double step) {
  for (double x = x0; x <= x1 + 1e-9; x += step) {
    for (double y = y0; y <= y1 + 1e-9; y += step) {
      for (double z = z0; z <= z1 + 1e-9; z += step) {
        cloud->emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      }
    }
  }
}

// A cluttered room as a fused laser + stereo cloud in base_link, ~20k points:
// floor in front of the robot, walls, boxes and chair-like clutter, a table
// top above the base, a shelf above the robot, posts. Deterministic.
std::vector<Eigen::Vector3f> cluttered_cloud() {
  std::vector<Eigen::Vector3f> cloud;
  add_box(&cloud, 0.3, 4.5, -2.0, 2.0, 0.0, 0.0, 0.05);       // floor seen by the stereo camera
  add_box(&cloud, 4.6, 4.6, -2.8, 2.8, 0.05, 1.2, 0.05);       // far wall
  add_box(&cloud, -1.0, 4.6, 2.8, 2.8, 0.05, 1.2, 0.07);       // side walls
  add_box(&cloud, -1.0, 4.6, -2.8, -2.8, 0.05, 1.2, 0.07);
  for (int i = 0; i < 8; ++i) {                                 // boxes and packages
    const double x = 0.9 + 0.45 * i;
    const double y = -1.8 + 0.5 * ((i * 5) % 8);
    add_box(&cloud, x, x + 0.25, y, y + 0.3, 0.05, 0.35, 0.04);
  }
  add_box(&cloud, 1.6, 2.4, 0.6, 1.4, 0.72, 0.72, 0.03);       // table top
  for (const double lx : {1.6, 2.4}) {
    for (const double ly : {0.6, 1.4}) add_box(&cloud, lx, lx + 0.03, ly, ly + 0.03, 0.05, 0.7, 0.02);  // legs
  }
  add_box(&cloud, 2.8, 3.6, -1.2, -0.4, 0.45, 0.45, 0.03);     // shelf at the mast's height
  for (int i = 0; i < 12; ++i) {                                // laser returns on thin clutter
    const double a = -1.2 + 0.2 * i;
    add_box(&cloud, 3.0 * std::cos(a), 3.0 * std::cos(a) + 0.04, 3.0 * std::sin(a), 3.0 * std::sin(a) + 0.04,
            0.2, 0.25, 0.01);
  }
  add_box(&cloud, 0.8, 1.4, -0.6, 0.6, 1.6, 1.6, 0.05);        // ceiling lamp: above the robot
  return cloud;
}

void BM_LocalCostmapUpdate(benchmark::State& state) {
  const std::vector<Eigen::Vector3f> cloud = cluttered_cloud();
  nav::LocalCostmap map;
  drivers::TimeNs now = 0;
  map.update(cloud, kSensor, {}, now);
  for (auto _ : state) {
    now += 200 * drivers::kNsPerMillisecond;
    map.update(cloud, kSensor, {}, now);
    benchmark::DoNotOptimize(map.combined_costs().data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_LocalCostmapUpdate)->Unit(benchmark::kMicrosecond);

// The same while the robot moves: the window shifts every update.
void BM_LocalCostmapUpdateMoving(benchmark::State& state) {
  const std::vector<Eigen::Vector3f> cloud = cluttered_cloud();
  nav::LocalCostmap map;
  drivers::TimeNs now = 0;
  double x = 0.0;
  for (auto _ : state) {
    now += 200 * drivers::kNsPerMillisecond;
    x += 0.04;
    map.update(cloud, kSensor, {x, 0.02 * x, 0.1}, now);
    benchmark::DoNotOptimize(map.combined_costs().data());
  }
}
BENCHMARK(BM_LocalCostmapUpdateMoving)->Unit(benchmark::kMicrosecond);

// The same room seen the way the viewpoint stack sees it (issue 13, item 3):
// the cloud as the camera's observation with the Pioneer's frustum, plus a
// level laser's returns (181 beams x 5 accumulated scans on the walls and the
// boxes at 0.357 m) with the scanner's fan. The wrapper benches above are the
// baseline: one observation that sees everything, the old costmap.
std::vector<nav::CostmapObservation> viewed_observations() {
  std::vector<nav::CostmapObservation> obs(2);
  const std::vector<Eigen::Vector3f> room = cluttered_cloud();
  for (int scan = 0; scan < 5; ++scan) {
    for (int beam = 0; beam < 181; ++beam) {
      const double a = (beam - 90) * std::numbers::pi / 180.0 + 0.001 * scan;
      const double c = std::cos(a);
      const double s = std::sin(a);
      // The nearer of the far wall and the side walls.
      double r = 8.0;
      if (c > 1e-6) r = std::min(r, (4.6 - 0.12) / c);
      if (std::fabs(s) > 1e-6) r = std::min(r, 2.8 / std::fabs(s));
      obs[0].points_base.emplace_back(static_cast<float>(0.12 + r * c), static_cast<float>(r * s), 0.357f);
    }
  }
  obs[0].origin_base = Eigen::Vector3f(0.12f, 0.0f, 0.357f);
  obs[0].view = nav::SensorView::planar_laser(nav::PlanarLaserView{});
  obs[1].points_base = room;
  obs[1].origin_base = Eigen::Vector3f(-0.01f, 0.06f, 0.522f);
  nav::CameraView camera;
  camera.optical_in_base.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  camera.optical_in_base.translation() = Eigen::Vector3d(-0.01, 0.06, 0.522);
  obs[1].view = nav::SensorView::camera(camera);
  return obs;
}

// The old path with the same points: laser and camera in one cloud.
void BM_LocalCostmapUpdateOldSamePoints(benchmark::State& state) {
  const std::vector<nav::CostmapObservation> obs = viewed_observations();
  std::vector<Eigen::Vector3f> cloud = obs[0].points_base;
  cloud.insert(cloud.end(), obs[1].points_base.begin(), obs[1].points_base.end());
  nav::LocalCostmap map;
  drivers::TimeNs now = 0;
  double x = 0.0;
  for (auto _ : state) {
    now += 200 * drivers::kNsPerMillisecond;
    x += 0.04;
    map.update(cloud, obs[1].origin_base, {x, 0.02 * x, 0.1}, now);
    benchmark::DoNotOptimize(map.combined_costs().data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_LocalCostmapUpdateOldSamePoints)->Unit(benchmark::kMicrosecond);

void BM_LocalCostmapUpdateViews(benchmark::State& state) {
  const std::vector<nav::CostmapObservation> obs = viewed_observations();
  nav::LocalCostmap map;
  drivers::TimeNs now = 0;
  double x = 0.0;
  for (auto _ : state) {
    now += 200 * drivers::kNsPerMillisecond;
    x += 0.04;
    map.update(obs, {x, 0.02 * x, 0.1}, now);
    benchmark::DoNotOptimize(map.combined_costs().data());
  }
  state.counters["points"] = static_cast<double>(obs[0].points_base.size() + obs[1].points_base.size());
}
BENCHMARK(BM_LocalCostmapUpdateViews)->Unit(benchmark::kMicrosecond);

nav::LocalCostmap bench_costmap() {
  nav::LocalCostmap map;
  map.update(cluttered_cloud(), kSensor, {}, 0);
  return map;
}

const drivers::Pose2D kGoal{4.0, 0.3, 0.0};

void BM_GridPlanner(benchmark::State& state) {
  const nav::LocalCostmap map = bench_costmap();
  nav::GridPlanner planner;
  std::size_t length = 0;
  for (auto _ : state) {
    const auto path = planner.plan(map, {0.0, 0.0, 0.0}, kGoal);
    length = path.size();
    benchmark::DoNotOptimize(path.data());
  }
  state.counters["path"] = static_cast<double>(length);
  state.counters["expanded"] = static_cast<double>(planner.last_expanded());
}
BENCHMARK(BM_GridPlanner)->Unit(benchmark::kMicrosecond);

// One DWA cycle, 20 x 20 samples, the global path cached (re-planned every
// replan_period = 0.2 s, i.e. every other cycle).
void BM_DwaCycle(benchmark::State& state) {
  const nav::LocalCostmap map = bench_costmap();
  nav::DwaPlanner dwa;
  nav::DwaResult r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.2, 0.0, kGoal, 0);
  for (auto _ : state) {
    r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.2, 0.0, kGoal, 0);
    benchmark::DoNotOptimize(r.command.linear_mps);
  }
  state.counters["sampled"] = static_cast<double>(r.sampled);
  state.counters["admissible"] = static_cast<double>(r.admissible);
}
BENCHMARK(BM_DwaCycle)->Unit(benchmark::kMicrosecond);

// The worst cycle: the A* re-plan included.
void BM_DwaCycleWithReplan(benchmark::State& state) {
  const nav::LocalCostmap map = bench_costmap();
  nav::DwaConfig config;
  config.replan_period_s = 0.0;
  nav::DwaPlanner dwa(config);
  nav::DwaResult r;
  for (auto _ : state) {
    r = dwa.compute(map, {0.0, 0.0, 0.0}, 0.2, 0.0, kGoal, 0);
    benchmark::DoNotOptimize(r.command.linear_mps);
  }
  state.counters["sampled"] = static_cast<double>(r.sampled);
  state.counters["admissible"] = static_cast<double>(r.admissible);
}
BENCHMARK(BM_DwaCycleWithReplan)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
