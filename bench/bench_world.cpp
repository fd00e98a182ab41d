// World stepping speed: the kitchen with 20 cans and the robot driving, at
// the default 1 ms step, against baselines measured in the same run:
//   floor_only     the same robot on a bare floor (the fixed cost of a step)
//   kitchen_0_cans the kitchen without the extra cans (the cans' cost)
// and with the per-step state hash on and off (the hash's cost).
#include <benchmark/benchmark.h>

#include <iostream>
#include <map>

#include "sim/package_resolver.h"
#include "sim/ray_caster.h"
#include "sim/robot_model.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace {

const std::filesystem::path kSource = NODSIM_SOURCE_DIR;

struct Models {
  sim::WorldModel world;
  sim::RobotModel robot;
};

sim::BodyModel can(int i) {
  sim::BodyModel b;
  b.name = "bench_can_" + std::to_string(i);
  b.is_static = false;
  b.mass_kg = 0.35;
  // A 5 x 4 grid in the open middle of the kitchen, 0.25 m apart.
  b.pose.translation() = Eigen::Vector3d(-0.6 + 0.25 * (i % 5), -0.5 + 0.25 * (i / 5), 0.0605);
  b.shapes.push_back({Eigen::Isometry3d::Identity(), sim::Cylinder{0.033, 0.12}, "can_aluminium"});
  return b;
}

Models load(const std::string& scene, int cans) {
  const sim::PackageResolver resolver({kSource / "robots", kSource / "worlds"});
  Models m{sim::load_world(kSource / "worlds" / scene, resolver), sim::load_robot(kSource / "robots/pioneer3dx/robot.yaml", resolver)};
  for (int i = 0; i < cans; ++i) m.world.bodies.push_back(can(i));
  return m;
}

// A bare floor of `size` x `size` m, its top at z = 0.
sim::WorldModel floor_only(double size = 10.0) {
  sim::WorldModel w;
  w.name = "floor_only";
  w.materials["default"] = sim::Material{"default"};
  sim::BodyModel floor;
  floor.name = "floor";
  floor.pose.translation().z() = -0.05;
  floor.shapes.push_back({Eigen::Isometry3d::Identity(), sim::Box{{size, size, 0.1}}, "default"});
  w.bodies.push_back(floor);
  return w;
}

void step_world(benchmark::State& state, const sim::WorldModel& world, const sim::RobotModel& robot, bool hash) {
  // The robot drives in a slow circle through the cans: contacts every step.
  sim::World w(world, &robot, {{-1.2, -0.2, 0.0}, 0.0});
  drivers::VelocityCommand c;
  c.linear_mps = 0.3;
  c.angular_radps = 0.25;
  w.set_velocity_command(c);
  for (int i = 0; i < 200; ++i) w.step();  // settle
  std::uint64_t sink = 0;
  for (auto _ : state) {
    w.step();
    if (hash) sink ^= w.state_hash();
  }
  benchmark::DoNotOptimize(sink);
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bodies"] = static_cast<double>(w.body_names().size());
}

void BM_Step_Kitchen20Cans(benchmark::State& state) {
  static const Models m = load("kitchen.yaml", 20);
  step_world(state, m.world, m.robot, true);
}
void BM_Step_Kitchen20Cans_NoHash(benchmark::State& state) {
  static const Models m = load("kitchen.yaml", 20);
  step_world(state, m.world, m.robot, false);
}
void BM_Step_Kitchen0Cans(benchmark::State& state) {
  static const Models m = load("kitchen.yaml", 0);
  step_world(state, m.world, m.robot, true);
}
void BM_Step_FloorOnly(benchmark::State& state) {
  static const Models m = load("kitchen.yaml", 0);
  static const sim::WorldModel floor = floor_only();
  step_world(state, floor, m.robot, true);
}

BENCHMARK(BM_Step_FloorOnly)->MinTime(1.0);
BENCHMARK(BM_Step_Kitchen0Cans)->MinTime(1.0);
BENCHMARK(BM_Step_Kitchen20Cans)->MinTime(1.0);
BENCHMARK(BM_Step_Kitchen20Cans_NoHash)->MinTime(1.0);

// Collects each run's time per step so the ratios can be printed at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) ns_per_step[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ns_per_step;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.ns_per_step;
  const auto ratio = [&](const char* a, const char* b) {
    if (!t.count(a) || !t.count(b)) return;
    std::cout << "ratio " << a << " / " << b << " = " << t.at(a) / t.at(b) << " (time per step)\n";
  };
  ratio("BM_Step_Kitchen20Cans/min_time:1.000", "BM_Step_FloorOnly/min_time:1.000");
  ratio("BM_Step_Kitchen20Cans/min_time:1.000", "BM_Step_Kitchen0Cans/min_time:1.000");
  ratio("BM_Step_Kitchen20Cans/min_time:1.000", "BM_Step_Kitchen20Cans_NoHash/min_time:1.000");
  benchmark::Shutdown();
  return 0;
}

// Resting bodies (issue 14): N cans standing on a 20 x 20 m floor, away
// from the robot, which drives straight. Build: the World and the ray
// caster made from it. Run: 10 s of 1 ms steps, the caster synced each
// step as the laser does. N = 0 is the baseline of both, in the same run.
sim::WorldModel floor_with_cans(int n) {
  sim::WorldModel w = floor_only(20.0);
  w.name = "floor_with_cans";
  for (int i = 0; i < n; ++i) {
    sim::BodyModel b;
    b.name = "can_" + std::to_string(i);
    b.is_static = false;
    b.mass_kg = 0.3;
    b.pose.translation() = Eigen::Vector3d(-9 + (i % 40) * 0.45, 2 + (i / 40) * 0.35, 0.06);
    b.shapes.push_back({Eigen::Isometry3d::Identity(), sim::Cylinder{0.033, 0.12}, "default"});
    w.bodies.push_back(b);
  }
  return w;
}

void BM_Build_RestingCans(benchmark::State& state) {
  static const Models m = load("kitchen.yaml", 0);
  const sim::WorldModel world = floor_with_cans(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    sim::World w(world, &m.robot, {{-8.0, -5.0, 0.0}, 0.0});
    sim::RayCaster caster(w, {w.robot_body_name()});
    benchmark::DoNotOptimize(&caster);
  }
}

void BM_Run10s_RestingCans(benchmark::State& state) {
  static const Models m = load("kitchen.yaml", 0);
  const sim::WorldModel world = floor_with_cans(static_cast<int>(state.range(0)));
  std::uint64_t hash = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::World w(world, &m.robot, {{-8.0, -5.0, 0.0}, 0.0});
    sim::RayCaster caster(w, {w.robot_body_name()});
    drivers::VelocityCommand c;
    c.linear_mps = 0.3;
    w.set_velocity_command(c);
    state.ResumeTiming();
    for (int i = 0; i < 10000; ++i) {
      w.step();
      caster.sync(w);
    }
    hash = w.state_hash();
  }
  state.counters["state_hash_low32"] = static_cast<double>(hash & 0xffffffffu);
}

BENCHMARK(BM_Build_RestingCans)->ArgName("cans")->Arg(0)->Arg(800)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Run10s_RestingCans)->ArgName("cans")->Arg(0)->Arg(800)->Unit(benchmark::kMillisecond)->Iterations(1);
