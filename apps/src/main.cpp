// nodsim: run, inspect, render, sweep and report scenarios. Exit codes in exit_codes.h.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <pcl/console/print.h>

#include "apps/commands.h"
#include "apps/exit_codes.h"

int main(int argc, char** argv) {
  // PCL reports on stderr what the stack handles itself ("RANSAC found no
  // model" on a cloud without a floor, ICP's warnings); the verdicts and
  // events.log say what matters. The process owns PCL's console: only
  // messages at PCL's "always" level still print.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  CLI::App app{"nodsim: deterministic simulation testbed for a nodding-laser service robot"};
  app.require_subcommand(1);

  apps::InspectOptions inspect;
  auto* inspect_cmd = app.add_subcommand("inspect", "Load a robot, world, scenario, URDF or mesh file and print what it holds");
  inspect_cmd->add_option("FILE", inspect.file, "File to inspect")->required();
  inspect_cmd->add_option("--package-path", inspect.package_path, "Folder searched for package:// URIs (repeatable)");

  apps::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a scenario and write its outputs");
  run_cmd->add_option("SCENARIO", run.scenario, "Scenario YAML file")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (created if missing)")->required();
  run_cmd->add_option("--package-path", run.package_path, "Folder searched for package:// URIs (repeatable)");
  run_cmd->add_flag("--step-hashes", run.step_hashes, "Also write the state hash after every physics step");
  run_cmd->add_option("--threads", run.threads, "Ray-casting threads (outputs are identical for any count)")->check(CLI::Range(1, 64));
  run_cmd->add_option("--set", run.set, "PATH=VALUE in place of the scenario's value: any field by its path, e.g. duration=36, start.x=0.5, stack.viewpoint.tracker.trim_fraction=0.2, events[0].at=3 (repeatable; validated as the file's)");
  run_cmd->add_flag("--motionless", run.motionless,
                    "Negative control: the stack runs, but every velocity command is replaced by zero before the base "
                    "gets it; a scenario that still passes asserts nothing about motion");

  run_cmd->add_option("--seed", run.seed, "One run with this seed, in place of the scenario's seed and its trials");
  run_cmd->add_flag("--wire", run.wire, "Run the stack in-process through exactly the conversions its ROS messages impose (float32 scan fields, yaw as a quaternion): the run --ros gives, bit for bit");
  run_cmd->add_flag("--ros", run.ros, "The stack runs in another process (nodsim-stack) over ROS topics, in lockstep (docs/ros.md); needs a master at ROS_MASTER_URI");
  run_cmd->add_option("--ros-config", run.ros_config, "With --ros: YAML of topics, frames, lockstep and time-outs (docs/ros.md)");
  run_cmd->add_option("--record", run.record, "With --ros: write every message sent and received to this ROS bag");
  run_cmd->add_flag("--profile", run.profile, "Also write profile.json: the wall time of loading, building, each scheduler client (physics, sensors, stack, ...) and the outputs");

  apps::SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "Run scenarios x parameter values x seeds (docs/sweeps.md); resumable");
  sweep_cmd->add_option("SWEEP", sweep.sweep, "Sweep YAML file")->required();
  sweep_cmd->add_option("--out", sweep.out_dir, "Output folder: runs/, results.csv, results.json (created if missing)")->required();
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "Runs at once (default: the number of cores)")->check(CLI::Range(1, 1024));
  sweep_cmd->add_option("--retries", sweep.retries, "Times a run that crashes or exits 3 runs again (default 1)")->check(CLI::Range(0, 100));
  sweep_cmd->add_option("--max-runs", sweep.max_runs, "A sweep with more runs is refused (default 10000)")->check(CLI::PositiveNumber);
  sweep_cmd->add_flag("--dry-run", sweep.dry_run, "Check the sweep file and list its runs; run nothing, write nothing");
  sweep_cmd->add_flag("--force", sweep.force, "Run into an --out made by a different version of the sweep file");
  sweep_cmd->add_option("--package-path", sweep.package_path, "Folder searched for package:// URIs (repeatable)");
  sweep_cmd->add_option("--executor", sweep.executor, "local (a process pool, default) or slurm (job arrays through sbatch)");
  sweep_cmd->add_option("--partition", sweep.partition, "Slurm: the partition (default: the cluster's)");
  sweep_cmd->add_option("--time", sweep.time_limit, "Slurm: each array task's time limit, as sbatch --time takes it");
  sweep_cmd->add_option("--mem", sweep.memory, "Slurm: each array task's memory, as sbatch --mem takes it");
  sweep_cmd->add_option("--chunk", sweep.chunk, "Slurm: runs per array task (default 10)")->check(CLI::Range(1, 100000));
  sweep_cmd->add_flag("--profile", sweep.profile, "Each run also writes profile.json (nodsim run --profile)");
  sweep_cmd->add_flag("--process-per-run", sweep.process_per_run,
                      "Each run in a fresh fork of the sweep instead of -j workers that run one run after another: the same results, "
                      "slower by a fork, a heap copy and an exit per run, and nothing a run leaves in its process reaches another");
  sweep_cmd->add_option("--only-runs", sweep.only_runs, "Internal: an array task's runs (indices), run here")->group("");

  apps::ReportOptions report;
  apps::StackCommandOptions stack;
  auto* stack_cmd = app.add_subcommand("stack", "Run the stack on drivers chosen by a file: sim (in-process), ros (topics) or replay (a bag) (docs/ros.md)");
  stack_cmd->add_option("--stack", stack.stack, "Stack YAML ({reactive: {...}} or {viewpoint: {...}}), or a scenario: its stack: section")->required();
  stack_cmd->add_option("--drivers", stack.drivers, "Drivers YAML: {sim: {scenario, out, seed}}, {ros: {...}} or {replay: {bag, record}} (default: ROS topics)");
  stack_cmd->add_option("--set", stack.set, "PATH=VALUE in place of the stack file's value (repeatable)");
  auto* report_cmd = app.add_subcommand("report", "Write one self-contained HTML report of a run, a trials run or a sweep (docs/reports.md)");
  report_cmd->add_option("DIR", report.dir, "The --out folder of nodsim run or nodsim sweep")->required();
  report_cmd->add_option("--out", report.out, "HTML file to write")->required();

  apps::RenderOptions render;
  auto* render_cmd = app.add_subcommand("render", "Render the state of a scenario at a sim time to a PNG (off-screen, no display needed)");
  render_cmd->add_option("SCENARIO", render.scenario, "Scenario YAML file")->required();
  render_cmd->add_option("--at", render.at_s, "Sim time to render (s)")->required();
  render_cmd->add_option("--camera", render.camera, "world, chase, top, stereo_left, stereo_right or one of the scenario's cameras");
  render_cmd->add_option("--out", render.out, "PNG file to write")->required();
  render_cmd->add_option("--width", render.width, "Image width (pixels)")->check(CLI::Range(1, 4096));
  render_cmd->add_option("--height", render.height, "Image height (pixels)")->check(CLI::Range(1, 4096));
  render_cmd->add_flag("--no-overlays", render.no_overlays, "Draw the scene only: no scan, maps or path");
  render_cmd->add_option("--package-path", render.package_path, "Folder searched for package:// URIs (repeatable)");
  render_cmd->add_option("--threads", render.threads, "Ray-casting threads for the run (the image is identical for any count)")->check(CLI::Range(1, 64));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? apps::kPassed : apps::kBadInput;
  }
  return apps::exit_code_of([&] {
    if (*inspect_cmd) return apps::inspect_command(inspect);
    if (*render_cmd) return apps::render_command(render);
    if (*report_cmd) return apps::report_command(report);
    if (*stack_cmd) return apps::stack_command(stack);
    if (*sweep_cmd) return apps::sweep_command(sweep, std::filesystem::read_symlink("/proc/self/exe").string());
    return apps::run_command(run);
  });
}
