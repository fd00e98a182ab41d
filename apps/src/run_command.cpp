// `nodsim run`: a scenario's run (or one per seed of its trials) and every
// output file: trajectory, events, snapshots, summary.json and junit.xml.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "apps/framing.h"
#include "apps/junit_report.h"
#include "apps/output_files.h"
#include "apps/package_roots.h"
#include "apps/plan_view.h"
#include "apps/run_files.h"
#include "apps/run_profile.h"
#include "apps/run_summary.h"
#include "apps/scenario_cameras.h"
#include "apps/snapshot_hooks.h"
#include "apps/stack_attachment.h"
#include "config/load_error.h"
#include "render/camera.h"
#include "sim/runner.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

void create_out_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw config::LoadError(dir.string(), 0, "--out", "cannot create the output folder: " + ec.message());
}

// --wire, --ros, --ros-config and --record, checked together.
StackLinkOptions link_options(const RunOptions& options) {
  StackLinkOptions link;
  if (options.wire && options.ros) throw config::LoadError("--wire", 0, "", "--wire and --ros exclude each other (--ros already applies the wire's conversions)");
  if (!options.ros && (!options.record.empty() || !options.ros_config.empty())) {
    throw config::LoadError(options.record.empty() ? "--ros-config" : "--record", 0, "", "needs --ros (the stack in another process over ROS)");
  }
  if (options.wire) link.mode = StackLinkOptions::Mode::kWire;
  if (!options.ros) return link;
  link.mode = StackLinkOptions::Mode::kRos;
  link.record = options.record;
  if (!options.ros_config.empty()) link.ros = rosio::load_ros_config(config::YamlNode::load_file(options.ros_config));
  return link;
}

// One run into `dir`: trajectory, events, snapshots, step hashes.
RunRecord run_once(const sim::Scenario& scenario, std::optional<std::uint64_t> seed, const fs::path& dir, const RunOptions& options,
                   double load_s) {
  const auto build_start = RunProfile::Clock::now();
  create_out_dir(dir);
  RunProfile profile;
  sim::RunOptions run_options;
  run_options.record_step_hashes = options.step_hashes;
  run_options.threads = options.threads;
  run_options.seed = seed;
  run_options.motionless = options.motionless;
  if (options.profile) run_options.tick_observer = profile.observer();
  AttachedStack stack;
  if (scenario.stack) run_options.attach_stack = attach_stack(scenario, &stack, link_options(options));
  const sim::ScenarioRunner* runner_ptr = nullptr;
  run_options.make_snapshot_hooks = [&](const sim::World& world) {
    return make_snapshot_hooks(dir, scenario, world, &runner_ptr->result().trajectory, &stack, options.renderers);
  };
  sim::ScenarioRunner runner(scenario, run_options);
  runner_ptr = &runner;
  const double build_s = seconds_since(build_start);
  const auto wall_start = std::chrono::steady_clock::now();
  RunRecord record;
  record.result = runner.run();
  record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const auto outputs_start = RunProfile::Clock::now();

  write_file(dir / "trajectory.csv", trajectory_csv(record.result));
  // The plan frames every assertion's figure as the run left it (the body touched, the viewpoint computed).
  sim::AssertionFigure figures;
  for (const auto& a : record.result.assertions) {
    figures.regions.insert(figures.regions.end(), a.figure.regions.begin(), a.figure.regions.end());
    figures.segments.insert(figures.segments.end(), a.figure.segments.begin(), a.figure.segments.end());
    figures.circles.insert(figures.circles.end(), a.figure.circles.begin(), a.figure.circles.end());
    figures.bodies.insert(figures.bodies.end(), a.figure.bodies.begin(), a.figure.bodies.end());
  }
  const render::Bounds focus = run_focus(scenario, runner.world(), record.result.trajectory, &figures);
  write_plan_view_png(dir / "snapshot_plan.png", runner.world(), record.result.trajectory, &focus);
  write_file(dir / "plan.json", plan_view_json(runner.world(), focus).dump() + "\n");
  write_file(dir / "events.log", events_log(record.result));
  if (options.step_hashes) write_file(dir / "step_hashes.txt", step_hashes_text(record.result));
  if (options.profile) {
    profile.add_phase("load", load_s);
    profile.add_phase("build", build_s);
    profile.add_phase("simulate", record.wall_s);
    profile.add_phase("outputs", seconds_since(outputs_start));
    nlohmann::json j = profile.json();
    j["sim_time_s"] = drivers::ns_to_seconds(record.result.sim_time_ns);
    write_file(dir / "profile.json", j.dump(2) + "\n");
  }
  return record;
}

void print_summary(const sim::Scenario& scenario, const nlohmann::json& summary, const fs::path& out_dir) {
  const bool passed = summary["passed"].get<bool>();
  const std::string control = summary.value("motionless", false) ? " (motionless)" : "";
  std::cout << "nodsim: " << scenario.name << control << ": " << (passed ? "passed" : "FAILED") << ", "
            << summary["sim_time_s"].get<double>() << " s simulated in " << std::setprecision(3)
            << summary["wall_time_s"].get<double>() << " s, state_hash " << summary["state_hash"].get<std::string>() << "\n";
  if (scenario.trials) {
    const auto& t = summary["table3"];
    std::cout << "  trials " << t["trials"] << ", success rate " << t["success_rate"] << ", execution time mean "
              << t["execution_time_mean_s"] << " s, stddev " << t["execution_time_stddev_s"] << " s\n";
  }
  for (const auto& f : summary["failures"]) std::cout << "  " << f.get<std::string>() << "\n";
  std::cout << "nodsim: outputs in " << fs::weakly_canonical(out_dir).string() << "\n";
}

// --set PATH=VALUE, each as the scenario loader takes it.
std::vector<sim::ScenarioOverride> overrides(const std::vector<std::string>& set) {
  std::vector<sim::ScenarioOverride> out;
  for (const auto& s : set) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw config::LoadError("--set " + s, 0, "", "expected PATH=VALUE (e.g. duration=36)");
    out.push_back({s.substr(0, eq), s.substr(eq + 1), ""});
  }
  return out;
}

// summary.json, junit.xml and the lines on stdout; the exit code.
int report(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, const RunOptions& options, const fs::path& out_dir) {
  nlohmann::json summary = summary_json(scenario, runs, options.threads);
  if (options.motionless) summary["motionless"] = true;
  if (options.wire) summary["stack_link"] = "wire";
  if (options.ros) summary["stack_link"] = "ros";
  std::string aborted;
  for (const auto& r : runs) {
    if (aborted.empty()) aborted = r.result.aborted;
  }
  if (!aborted.empty()) summary["aborted"] = aborted;
  const bool passed = summary["passed"].get<bool>();
  write_file(out_dir / "summary.json", summary.dump(2) + "\n");
  write_file(out_dir / "junit.xml", junit_xml(scenario, runs, passed));
  print_summary(scenario, summary, out_dir);
  if (!aborted.empty()) return kAborted;
  return passed ? kPassed : kFailed;
}

}  // namespace

int run_command(const RunOptions& options) {
  const fs::path scenario_file(options.scenario);
  const fs::path out_dir(options.out_dir);
  create_out_dir(out_dir);
  const auto load_start = RunProfile::Clock::now();
  sim::Scenario scenario =
      sim::load_scenario(scenario_file, make_resolver(options.package_path, scenario_file, options.meshes), overrides(options.set));
  check_cameras(scenario);
  // Loaded once for every trial: the first run's profile counts it.
  double load_s = seconds_since(load_start);
  const auto once = [&](std::optional<std::uint64_t> seed, const fs::path& dir) {
    RunRecord r = run_once(scenario, seed, dir, options, load_s);
    load_s = 0.0;
    return r;
  };

  if (options.ros && scenario.trials && !options.seed) {
    throw config::LoadError(scenario_file.string(), 0, "--ros",
                            "runs one run against one stack process; this scenario has trials: give --seed N for one of them");
  }
  std::vector<RunRecord> runs;
  if (options.seed) {
    // One run of a trials scenario (a sweep's): its assertions, not its rate.
    scenario.trials.reset();
    runs.push_back(once(options.seed, out_dir));
  } else if (!scenario.trials) {
    runs.push_back(once(std::nullopt, out_dir));
  } else {
    // A line per trial: ten viewpoint trials take minutes, and CI logs and
    // terminals alike should show they are moving.
    const std::size_t n = scenario.trials->seeds.size();
    double wall = 0.0;
    std::size_t failed = 0;
    for (const std::uint64_t seed : scenario.trials->seeds) {
      runs.push_back(once(seed, out_dir / ("seed_" + std::to_string(seed))));
      wall += runs.back().wall_s;
      failed += runs.back().result.passed ? 0 : 1;
      const double eta = wall / static_cast<double>(runs.size()) * static_cast<double>(n - runs.size());
      char line[160];
      std::snprintf(line, sizeof line, "  trial %zu/%zu (seed %llu): %s in %.1f s; %zu failed so far, ETA %.0f s\n", runs.size(), n,
                    static_cast<unsigned long long>(seed), runs.back().result.passed ? "passed" : "failed", runs.back().wall_s, failed, eta);
      std::cout << line << std::flush;
    }
  }
  return report(scenario, runs, options, out_dir);
}

}  // namespace apps
