// The virtual maps' update (first paper, section 4.4): per 181-beam scan,
// the stages separately and together, on scans the simulator produced in
// the kitchen while the robot drove and turned (so every update transforms).
// Target: one obstacle + structure map update within 20 us.
#include <benchmark/benchmark.h>

#include <bit>
#include <cstdint>

#include "perception/floor_classifier.h"
#include "perception/laser_projection.h"
#include "perception/virtual_maps.h"
#include "sim/package_resolver.h"
#include "sim/robot_model.h"
#include "sim/scheduler.h"
#include "sim/sim_sensors.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace {

struct Recorded {
  std::vector<drivers::LaserScan> scans;
  std::vector<drivers::Pose2D> odometry;
};

const Recorded& recording() {
  static const Recorded r = [] {
    const std::filesystem::path src = NODSIM_SOURCE_DIR;
    const sim::PackageResolver resolver({src / "robots", src / "worlds"});
    const sim::WorldModel world = sim::load_world(src / "worlds/kitchen.yaml", resolver);
    const sim::RobotModel robot = sim::load_robot(src / "robots/pioneer3dx/robot.yaml", resolver);
    sim::World w(world, &robot, {{0.0, 0.0, 0.0}, 0.0});
    sim::SensorsConfig config;
    config.stereo_enabled = false;
    sim::SimSensors sensors(&w, config, 1, 1);
    sim::Scheduler scheduler;
    scheduler.add_periodic("physics", w.step_ns(), w.step_ns(), [&](const sim::Tick&) { w.step(); });
    sensors.register_clients(&scheduler, w.step_ns());
    Recorded out;
    scheduler.add_periodic("record", w.step_ns(), 0, [&](const sim::Tick&) {
      drivers::LaserScan s;
      while (sensors.laser().next_scan(&s)) {
        out.scans.push_back(s);
        out.odometry.push_back(sensors.base().odometry().pose);
      }
    });
    sensors.base().send({0, "base_link", 0.3, 0.4});
    scheduler.run_until(2 * drivers::kNsPerSecond);
    return out;
  }();
  return r;
}

void BM_Maps_Project(benchmark::State& state) {
  const Recorded& r = recording();
  // As VirtualMaps::update projects: the beams' table and the points' storage kept.
  perception::BeamDirections beams;
  std::vector<perception::ScanPoint> points;
  std::size_t i = 0;
  for (auto _ : state) {
    perception::project_scan(r.scans[i++ % r.scans.size()], perception::LaserMount{}, &beams, &points);
    benchmark::DoNotOptimize(points.data());
  }
}

void BM_Maps_ClassifyFloor(benchmark::State& state) {
  const Recorded& r = recording();
  std::vector<std::vector<perception::ScanPoint>> points;
  for (const auto& s : r.scans) points.push_back(perception::project_scan(s, perception::LaserMount{}));
  std::vector<perception::PointClass> classes;
  std::size_t i = 1;
  for (auto _ : state) {
    const std::size_t k = i++ % (points.size() - 1) + 1;
    perception::classify_floor(points[k], points[k - 1], perception::FloorConfig{}, perception::LaserMount{}.translation.z(), &classes);
    benchmark::DoNotOptimize(classes.data());
  }
}

void BM_Maps_Transform(benchmark::State& state) {
  perception::MapConfig never_forget;
  never_forget.max_transformations = 1 << 30;  // keep the map full for every iteration
  perception::VirtualMap map(perception::MapType::kObstacle, never_forget);
  for (int b = 0; b < map.size(); ++b) map.insert({2.0 * std::cos(map.bin_angle(b)), 2.0 * std::sin(map.bin_angle(b)), 0.1});
  for (auto _ : state) map.transform({0.004, 0.0, 0.005});
}

// The whole update: pose shift, projection (eq. 3), floor classification,
// both maps' transformation, removal and replacement.
void BM_Maps_Update(benchmark::State& state) {
  const Recorded& r = recording();
  perception::VirtualMaps maps(perception::VirtualMapsConfig{});
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % r.scans.size();
    maps.update(r.scans[k], r.odometry[k]);
  }
  state.counters["beams"] = static_cast<double>(r.scans.front().ranges_m.size());
}

// FNV-1a over the bits of both maps' bins, folded to 48 bits (exact as a
// benchmark counter): equal across versions when the update is unchanged.
double checksum(const perception::VirtualMaps& maps) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto add = [&](std::uint64_t v) {
    for (int byte = 0; byte < 8; ++byte) h = (h ^ ((v >> (8 * byte)) & 0xff)) * 1099511628211ULL;
  };
  for (const perception::VirtualMap* map : {&maps.obstacles(), &maps.structure()}) {
    for (int b = 0; b < map->size(); ++b) {
      const perception::MapPoint& p = map->at(b);
      for (const double v : {p.x_m, p.y_m, p.z_m, p.d_m, p.theta_rad}) add(std::bit_cast<std::uint64_t>(v));
      add(static_cast<std::uint64_t>(p.transformations) * 2 + (p.dummy ? 1 : 0));
    }
  }
  return static_cast<double>(h >> 16);
}

// The update with a fixed number of updates (ten passes over the
// recording), for instruction counts that compare across versions
// (valgrind --tool=callgrind --toggle-collect='perception::VirtualMaps::update*'),
// and the final maps' checksum.
void BM_Maps_UpdateFixed(benchmark::State& state) {
  const Recorded& r = recording();
  perception::VirtualMaps maps(perception::VirtualMapsConfig{});
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % r.scans.size();
    maps.update(r.scans[k], r.odometry[k]);
  }
  state.counters["scans"] = static_cast<double>(r.scans.size());
  state.counters["checksum"] = checksum(maps);
}

BENCHMARK(BM_Maps_Project)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Maps_ClassifyFloor)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Maps_Transform)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Maps_Update)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Maps_UpdateFixed)->Unit(benchmark::kMicrosecond)->Iterations(1500);

}  // namespace
