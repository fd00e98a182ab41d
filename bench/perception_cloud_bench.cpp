// The fused-cloud cycle (second paper, section 3.2, Algorithm 1) and the
// object detection on it (section 3.3, Algorithm 2), stage by stage and
// whole, on what the simulator produced in the kitchen (worlds/kitchen.yaml)
// with the Pioneer at (0.5, 0) and the default sensors: a 320 x 240 stereo
// frame and 15 laser scans per 5 Hz cycle. view:0 faces +x, toward the
// cabinets, whose white fronts are textureless (the block matcher finds no
// depth there: a laser-only cloud); view:1 faces -x, toward the painted
// west wall and the table, where 86% of the pixels have depth (a worst case
// for the stereo stages). One core: no threads anywhere.
// Target (the issue): one cycle (laser + stereo, k = 5, ICP, clustering)
// within 50 ms: BM_Cloud_RobotCycle, the path the robot runs
// (stack::ViewpointStack::on_frame: the cycle, its accumulated cloud at the
// registration's voxel size, the detection on that). BM_Cloud_CycleAndDetect
// detects on the full accumulated cloud instead, as
// tests/perception_in_sim/objects_test.cpp does; no robot runs that.
#include <benchmark/benchmark.h>
#include <pcl/filters/voxel_grid.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "perception/camera_view.h"
#include "perception/cloud_fusion.h"
#include "perception/object_detector.h"
#include "sim/package_resolver.h"
#include "sim/robot_model.h"
#include "sim/scheduler.h"
#include "sim/sim_sensors.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace {

using perception::Cloud;
using perception::CameraMount;
using perception::CloudFusion;
using perception::FusionConfig;
using perception::LaserMount;
using perception::TimedScan;

// Six consecutive cycles' inputs: enough for a full FIFO (k = 5) plus one.
struct Inputs {
  std::vector<drivers::StereoFrame> frames;
  std::vector<std::vector<TimedScan>> scans;  // since the previous frame
  std::vector<drivers::Pose2D> odometry;      // at each frame
};

// The robot stands still: the odometry shifts are zero, ICP still runs.
Inputs record(int view) {
  const std::filesystem::path src = NODSIM_SOURCE_DIR;
  const sim::PackageResolver resolver({src / "robots", src / "worlds"});
  const sim::WorldModel world = sim::load_world(src / "worlds/kitchen.yaml", resolver);
  const sim::RobotModel robot = sim::load_robot(src / "robots/pioneer3dx/robot.yaml", resolver);
  sim::World w(world, &robot, {{0.5, 0.0, view == 0 ? 0.0 : 3.14159265358979}, 0.0});
  sim::SimSensors sensors(&w, sim::SensorsConfig{}, 1, 1);
  sim::Scheduler scheduler;
  scheduler.add_periodic("physics", w.step_ns(), w.step_ns(), [&](const sim::Tick&) { w.step(); });
  sensors.register_clients(&scheduler, w.step_ns());
  Inputs out;
  std::vector<TimedScan> pending;
  scheduler.add_periodic("record", w.step_ns(), w.step_ns(), [&](const sim::Tick&) {
    drivers::LaserScan s;
    while (sensors.laser().next_scan(&s)) pending.push_back({s, sensors.base().odometry().pose});
    drivers::StereoFrame f;
    while (sensors.stereo().next_frame(&f)) {
      out.frames.push_back(std::move(f));
      out.scans.push_back(std::move(pending));
      out.odometry.push_back(sensors.base().odometry().pose);
      pending.clear();
    }
  });
  // The first frame comes at t = 0 without scans; skip it and keep six.
  scheduler.run_until(1300 * drivers::kNsPerMillisecond);
  out.frames.erase(out.frames.begin());
  out.scans.erase(out.scans.begin());
  out.odometry.erase(out.odometry.begin());
  out.frames.resize(6);
  out.scans.resize(6);
  out.odometry.resize(6);
  return out;
}

const Inputs& inputs(int view) {
  static const Inputs views[2] = {record(0), record(1)};
  return views[view];
}

CloudFusion make_fusion() {
  return CloudFusion(perception::FusionConfig{}, perception::CameraMount{}, perception::LaserMount{});
}

// A fusion whose FIFO holds the first k - 1 cycles; the next input is in[k - 1].
std::unique_ptr<CloudFusion> primed_fusion(const Inputs& in) {
  auto fusion = std::make_unique<CloudFusion>(perception::FusionConfig{}, perception::CameraMount{}, perception::LaserMount{});
  const auto k = static_cast<std::size_t>(fusion->config().k);
  for (std::size_t i = 0; i + 1 < k; ++i) fusion->cycle(in.frames[i], in.scans[i], in.odometry[i]);
  return fusion;
}

// Algorithm 1, lines 3-8 for the camera: NaN removal, near/far cut, SOR, base_link.
void BM_Cloud_StereoToBase(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const CloudFusion fusion = make_fusion();
  perception::FusionStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(fusion.stereo_to_base(in.frames[0], &stats));
  state.counters["pixels"] = static_cast<double>(stats.stereo_pixels);
  state.counters["valid"] = static_cast<double>(stats.stereo_valid);
  state.counters["in_range"] = static_cast<double>(stats.stereo_in_range);
  state.counters["after_sor"] = static_cast<double>(stats.stereo_filtered);
}

// The same without SOR (the paper: "the execution time almost halves by
// avoiding statistical outlier removal").
void BM_Cloud_StereoToBaseWithoutSor(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  perception::FusionConfig config;
  config.sor_enabled = false;
  const CloudFusion fusion(config, perception::CameraMount{}, perception::LaserMount{});
  for (auto _ : state) benchmark::DoNotOptimize(fusion.stereo_to_base(in.frames[0], nullptr));
}

// Lines 2-3 and 9 for the laser: equation (3) per scan, odometry shift,
// fusion with priority to the laser.
void BM_Cloud_LaserProjectionAndFusion(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const CloudFusion fusion = make_fusion();
  const Cloud::Ptr stereo = fusion.stereo_to_base(in.frames[0], nullptr);
  perception::FusionStats stats;
  for (auto _ : state) {
    const Cloud::Ptr laser = fusion.laser_to_base(in.scans[0], in.odometry[0], &stats);
    benchmark::DoNotOptimize(fusion.fuse(*laser, *stereo, &stats));
  }
  state.counters["scans"] = static_cast<double>(in.scans[0].size());
  state.counters["laser"] = static_cast<double>(stats.laser_points);
  state.counters["stereo_kept"] = static_cast<double>(stats.stereo_fused);
}

// Lines 16-19 for one past cloud: the current cloud's voxel grid and
// neighbour grids, ICP of the previous cycle's voxels and the correspondence
// check (the past cloud's voxels come from the FIFO, made when it was current).
void BM_Cloud_VoxelAndIcpOnePast(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const CloudFusion fusion = make_fusion();
  const auto fused = [&](std::size_t i) {
    return fusion.fuse(*fusion.laser_to_base(in.scans[i], in.odometry[i], nullptr),
                       *fusion.stereo_to_base(in.frames[i], nullptr), nullptr);
  };
  const Cloud::Ptr past_voxels = fusion.downsample(*fused(0));
  const Cloud::Ptr current = fused(1);
  const Eigen::Isometry3d guess =
      drivers::to_isometry(in.odometry[1]).inverse() * drivers::to_isometry(in.odometry[0]);
  perception::Registration r;
  std::size_t voxels = 0;
  for (auto _ : state) {
    const Cloud::Ptr current_voxels = fusion.downsample(*current);
    const perception::RegistrationTarget target = fusion.prepare_target(current_voxels);
    r = fusion.register_past(*past_voxels, guess, target);
    voxels = current_voxels->size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["voxels"] = static_cast<double>(voxels);
  state.counters["past_voxels"] = static_cast<double>(past_voxels->size());
  state.counters["fraction"] = r.correspondence_fraction;
  state.counters["accepted"] = r.accepted ? 1.0 : 0.0;
}

// The whole of Algorithm 1 with a full FIFO: each iteration is the cycle
// after k - 1 others (the inputs rotate, so ICP always meets other clouds).
void BM_Cloud_FullCycleK5(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  std::size_t i = static_cast<std::size_t>(fusion->config().k) - 1;
  for (auto _ : state) {
    const std::size_t j = i++ % in.frames.size();
    benchmark::DoNotOptimize(fusion->cycle(in.frames[j], in.scans[j], in.odometry[j]).size());
  }
  const perception::FusionStats& s = fusion->stats();
  state.counters["fused"] = static_cast<double>(s.fused);
  state.counters["output"] = static_cast<double>(s.output);
  state.counters["accepted"] = static_cast<double>(s.past_accepted);
  state.counters["rejected"] = static_cast<double>(s.past_rejected);
}

// Algorithm 2 on the accumulated cloud of a k = 5 cycle.
void BM_Cloud_Detect(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const std::size_t k = static_cast<std::size_t>(fusion->config().k) - 1;
  const Cloud cloud = fusion->cycle(in.frames[k], in.scans[k], in.odometry[k]);
  const perception::DetectorConfig config;
  std::size_t objects = 0;
  for (auto _ : state) {
    const auto found = perception::detect_objects(cloud, config);
    objects = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["objects"] = static_cast<double>(objects);
}

// The accumulated cloud of a k = 5 cycle at the registration's voxel size:
// what the robot's costmap and detector get (stack::ViewpointStack::on_frame).
void BM_Cloud_DownsampleAccumulated(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const std::size_t k = static_cast<std::size_t>(fusion->config().k) - 1;
  const Cloud cloud = fusion->cycle(in.frames[k], in.scans[k], in.odometry[k]);
  FusionConfig priority_config = fusion->config();
  priority_config.voxel_laser_priority = true;  // the hash (the default is PCL's VoxelGrid, the baseline below)
  const CloudFusion priority(priority_config, CameraMount{}, LaserMount{});
  std::size_t voxels = 0;
  for (auto _ : state) {
    const Cloud::Ptr down = priority.downsample(cloud);
    voxels = down->size();
    benchmark::DoNotOptimize(down->data());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
  state.counters["voxels"] = static_cast<double>(voxels);
}

// The baseline for the one above, in the same run: PCL's VoxelGrid on the
// same cloud (one mean per voxel, laser and camera points averaged), which
// CloudFusion::downsample replaced by detail::SparseVoxels with the laser's
// priority.
void BM_Cloud_DownsampleAccumulatedPclVoxelGrid(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const std::size_t k = static_cast<std::size_t>(fusion->config().k) - 1;
  const Cloud::Ptr cloud(new Cloud(fusion->cycle(in.frames[k], in.scans[k], in.odometry[k])));
  const auto leaf = static_cast<float>(fusion->config().voxel_leaf_m);
  std::size_t voxels = 0;
  for (auto _ : state) {
    Cloud down;
    pcl::VoxelGrid<pcl::PointXYZRGB> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(down);
    voxels = down.size();
    benchmark::DoNotOptimize(down.data());
  }
  state.counters["points"] = static_cast<double>(cloud->size());
  state.counters["voxels"] = static_cast<double>(voxels);
}

// Algorithm 2 on that voxel cloud, as the robot runs it.
void BM_Cloud_DetectOnVoxels(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const std::size_t k = static_cast<std::size_t>(fusion->config().k) - 1;
  const Cloud::Ptr cloud = fusion->downsample(fusion->cycle(in.frames[k], in.scans[k], in.odometry[k]));
  const perception::DetectorConfig config;
  std::size_t objects = 0;
  for (auto _ : state) {
    const auto found = perception::detect_objects(*cloud, config);
    objects = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["points"] = static_cast<double>(cloud->size());
  state.counters["objects"] = static_cast<double>(objects);
}

// The same with the sensors' view (camera_view.h): the cut flags, the
// completions and the merge of laser parts, in the same run as the above
// for the time ratio. The recorded laser nods (it is not the viewpoint
// stack's level one), so the view has no laser plane.
void BM_Cloud_DetectOnVoxelsWithView(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const std::size_t k = static_cast<std::size_t>(fusion->config().k) - 1;
  const Cloud::Ptr cloud = fusion->downsample(fusion->cycle(in.frames[k], in.scans[k], in.odometry[k]));
  const perception::DetectorConfig config;
  perception::SensorView view =
      perception::sensor_view(perception::CameraMount{}, in.frames[k], fusion->config(), perception::LaserMount{});
  view.laser_plane_z_m.reset();  // the recorded laser nods: its points measure heights
  std::size_t objects = 0, laser_only = 0, cut = 0;
  for (auto _ : state) {
    const auto found = perception::detect_objects(*cloud, config, view);
    objects = found.size();
    benchmark::DoNotOptimize(found.data());
    laser_only = cut = 0;
    for (const auto& o : found) {
      laser_only += o.laser_only;
      cut += o.cut_side || o.cut_top || o.cut_bottom;
    }
  }
  state.counters["points"] = static_cast<double>(cloud->size());
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["laser_only"] = static_cast<double>(laser_only);
  state.counters["cut"] = static_cast<double>(cut);
  std::size_t laser_voxels = 0;
  for (const auto& p : *cloud) laser_voxels += perception::is_laser_point(p);
  state.counters["laser_points"] = static_cast<double>(laser_voxels);
}

// FNV-1a over the bits of what the robot's path makes from the inputs (two
// cycles after a full FIFO: the voxel cloud and the objects), folded to 48
// bits (exact as a counter): equal across versions when the path is unchanged.
double robot_path_checksum(const Inputs& in) {
  const auto fusion = primed_fusion(in);
  std::uint64_t h = 1469598103934665603ULL;
  const auto add = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  };
  const auto k = static_cast<std::size_t>(fusion->config().k) - 1;
  for (std::size_t j = k; j < k + 2; ++j) {
    const Cloud::Ptr cloud = fusion->downsample(fusion->cycle(in.frames[j], in.scans[j], in.odometry[j]));
    for (const auto& p : *cloud) {
      const float xyz[3] = {p.x, p.y, p.z};
      add(xyz, sizeof xyz);
      add(&p.rgba, sizeof p.rgba);
    }
    for (const auto& o : perception::detect_objects(*cloud, perception::DetectorConfig{})) {
      const double v[8] = {o.centroid.x(), o.centroid.y(), o.centroid.z(), o.min.x(), o.min.y(), o.max.x(), o.max.y(), o.radius_m};
      add(v, sizeof v);
    }
  }
  return static_cast<double>(h >> 16);
}

// The target as the robot runs it (stack::ViewpointStack::on_frame):
// one fused-cloud cycle with k = 5, the accumulated cloud downsampled, the
// detection on it.
void BM_Cloud_RobotCycle(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const perception::DetectorConfig config;
  std::size_t i = static_cast<std::size_t>(fusion->config().k) - 1;
  for (auto _ : state) {
    const std::size_t j = i++ % in.frames.size();
    const Cloud::Ptr cloud = fusion->downsample(fusion->cycle(in.frames[j], in.scans[j], in.odometry[j]));
    const auto found = perception::detect_objects(*cloud, config);
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["checksum"] = robot_path_checksum(in);
}

// One fused-cloud cycle with k = 5 and the detection on the full
// accumulated cloud (the path of tests/perception_in_sim/objects_test.cpp,
// not the robot's).
void BM_Cloud_CycleAndDetect(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  const auto fusion = primed_fusion(in);
  const perception::DetectorConfig config;
  std::size_t i = static_cast<std::size_t>(fusion->config().k) - 1;
  for (auto _ : state) {
    const std::size_t j = i++ % in.frames.size();
    const auto found = perception::detect_objects(fusion->cycle(in.frames[j], in.scans[j], in.odometry[j]), config);
    benchmark::DoNotOptimize(found.data());
  }
}

// The same with the paper's simplified pipeline, without SOR.
void BM_Cloud_CycleAndDetectWithoutSor(benchmark::State& state) {
  const Inputs& in = inputs(static_cast<int>(state.range(0)));
  perception::FusionConfig no_sor;
  no_sor.sor_enabled = false;
  CloudFusion fusion(no_sor, perception::CameraMount{}, perception::LaserMount{});
  const auto k = static_cast<std::size_t>(no_sor.k);
  for (std::size_t i = 0; i + 1 < k; ++i) fusion.cycle(in.frames[i], in.scans[i], in.odometry[i]);
  const perception::DetectorConfig config;
  std::size_t i = k - 1;
  for (auto _ : state) {
    const std::size_t j = i++ % in.frames.size();
    const auto found = perception::detect_objects(fusion.cycle(in.frames[j], in.scans[j], in.odometry[j]), config);
    benchmark::DoNotOptimize(found.data());
  }
}

BENCHMARK(BM_Cloud_StereoToBase)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_StereoToBaseWithoutSor)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_LaserProjectionAndFusion)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_VoxelAndIcpOnePast)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_FullCycleK5)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_Detect)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_DownsampleAccumulated)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_DownsampleAccumulatedPclVoxelGrid)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_DetectOnVoxels)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_DetectOnVoxelsWithView)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_RobotCycle)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_CycleAndDetect)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud_CycleAndDetectWithoutSor)->ArgName("view")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
