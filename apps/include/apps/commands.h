#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/triangle_mesh.h"

namespace apps {

class RendererPool;

struct InspectOptions {
  std::string file;
  std::vector<std::string> package_path;
};
int inspect_command(const InspectOptions& options);

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> package_path;
  bool step_hashes = false;  // also write step_hashes.txt, one hash per physics step
  int threads = 2;           // ray-casting threads; outputs do not depend on it
  std::vector<std::string> set;  // PATH=VALUE overrides of the scenario's fields (--set)
  bool motionless = false;       // negative control: every velocity command replaced by zero (sim::RunOptions::motionless)
  std::optional<std::uint64_t> seed;  // one run with this seed, in place of the scenario's seed and trials (--seed)
  bool profile = false;               // also write profile.json: where the wall time went (--profile)
  bool wire = false;                  // the stack in-process through the ROS messages' conversions (--wire)
  bool ros = false;                   // the stack in another process over ROS topics (--ros; docs/ros.md)
  std::string ros_config;             // topics, lockstep, time-outs (--ros-config FILE; empty: the defaults)
  std::string record;                 // with --ros: every message into this bag (--record FILE.bag)
  std::shared_ptr<sim::MeshCache> meshes;  // meshes loaded before (a sweep's); null: load them
  std::shared_ptr<RendererPool> renderers; // renderers made before (a sweep's); null: the run's own
};
int run_command(const RunOptions& options);

struct RenderOptions {
  std::string scenario;
  double at_s = 0.0;            // sim time to render (s)
  std::string camera = "world";  // render::camera_names()
  std::string out;               // PNG file
  int width = 640;               // pixels
  int height = 480;              // pixels
  bool no_overlays = false;      // scene only: no maps, scan or path
  std::vector<std::string> package_path;
  int threads = 2;               // ray-casting threads for the run up to --at; the picture does not depend on it
};
int render_command(const RenderOptions& options);

struct SweepOptions {
  std::string sweep;          // the sweep file
  std::string out_dir;        // DIR: runs/, sweep.json, results.csv, results.json
  int jobs = 0;               // runs at once; 0: the number of cores
  int retries = 1;            // a run that crashes or exits 3 runs again up to this many times
  std::size_t max_runs = 10000;  // a larger sweep is refused
  bool force = false;         // run into a DIR made by a different sweep file
  std::vector<std::string> package_path;
  std::string executor = "local";  // local: a process pool; slurm: job arrays (sbatch --array)
  std::string partition;      // Slurm: the partition (empty: the cluster's default)
  std::string time_limit;     // Slurm: each array task's time limit (sbatch --time; empty: the partition's)
  std::string memory;         // Slurm: each array task's memory (sbatch --mem; empty: the partition's)
  int chunk = 0;              // Slurm: runs per array task (0: about 4 tasks a CPU... see docs/sweeps.md)
  bool dry_run = false;       // check the sweep and list its runs, run nothing
  bool profile = false;       // each run writes profile.json
  bool process_per_run = false;  // each run in a fresh fork of the sweep, not in a worker that runs one after another
  std::string only_runs;      // internal: an array task's runs (indices, comma-separated), run here with -j 1
};
// nodsim report DIR --out FILE (docs/reports.md): one self-contained HTML
// page of a run, a trials run or a sweep. Exit 0 written, 2 bad input.
struct ReportOptions {
  std::string dir;  // a nodsim run or nodsim sweep --out folder
  std::string out;  // the HTML file
};
int report_command(const ReportOptions& options);

int sweep_command(const SweepOptions& options, const std::string& nodsim_executable);

// nodsim stack --stack FILE --drivers FILE (docs/ros.md): the stack on the
// drivers the file names: {sim: {scenario, out, seed, threads}} runs it in
// the simulator, in-process; {ros: {...}} and {replay: {...}} as nodsim-stack.
struct StackCommandOptions {
  std::string stack;             // a stack file, or a scenario whose stack: is used
  std::string drivers;           // empty: ROS topics with the defaults
  std::vector<std::string> set;  // PATH=VALUE overrides of the stack file
};
int stack_command(const StackCommandOptions& options);

}  // namespace apps
