#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "exit_codes.h"
#include "junit_report.h"
#include "output_files.h"
#include "package_roots.h"
#include "plan_view.h"
#include "render/camera.h"
#include "snapshot_hooks.h"
#include "stack_attachment.h"
#include "config/load_error.h"
#include "sim/runner.h"
#include "sim/state_hasher.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

std::string trajectory_csv(const sim::RunResult& r) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "t_s,x_m,y_m,z_m,yaw_rad,vx_mps,vy_mps,vz_mps,wz_radps,odom_x_m,odom_y_m,odom_yaw_rad\n";
  for (const auto& s : r.trajectory) {
    const auto& p = s.robot.pose;
    const double yaw = std::atan2(p.linear()(1, 0), p.linear()(0, 0));
    out << drivers::ns_to_seconds(s.stamp_ns) << "," << p.translation().x() << "," << p.translation().y() << ","
        << p.translation().z() << "," << yaw << "," << s.robot.linear_velocity.x() << "," << s.robot.linear_velocity.y()
        << "," << s.robot.linear_velocity.z() << "," << s.robot.angular_velocity.z() << "," << s.odometry.pose.x_m << ","
        << s.odometry.pose.y_m << "," << s.odometry.pose.yaw_rad << "\n";
  }
  return out.str();
}

nlohmann::json assertion_json(const sim::AssertionResult& a) {
  nlohmann::json j;
  j["kind"] = a.kind;
  j["line"] = a.line;
  j["passed"] = a.passed;
  j["message"] = a.message;
  j["t_s"] = a.at_ns >= 0 ? nlohmann::json(drivers::ns_to_seconds(a.at_ns)) : nlohmann::json(nullptr);
  if (!a.snapshot.empty()) j["snapshot"] = a.snapshot;
  return j;
}

// One run into `dir`: trajectory, events, snapshots, step hashes.
RunRecord run_once(const sim::Scenario& scenario, std::optional<std::uint64_t> seed, const fs::path& dir, const RunOptions& options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw config::LoadError(dir.string(), 0, "--out", "cannot create the output folder: " + ec.message());
  sim::RunOptions run_options;
  run_options.record_step_hashes = options.step_hashes;
  run_options.threads = options.threads;
  run_options.seed = seed;
  AttachedStack stack;
  if (scenario.stack) run_options.attach_stack = attach_stack(scenario, &stack);
  const sim::ScenarioRunner* runner_ptr = nullptr;
  run_options.make_snapshot_hooks = [&](const sim::World& world) {
    return make_snapshot_hooks(dir, scenario, world, &runner_ptr->result().trajectory, &stack);
  };
  sim::ScenarioRunner runner(scenario, run_options);
  runner_ptr = &runner;
  const auto wall_start = std::chrono::steady_clock::now();
  RunRecord record;
  record.result = runner.run();
  record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const sim::RunResult& result = record.result;

  write_file(dir / "trajectory.csv", trajectory_csv(result));
  write_plan_view_png(dir / "snapshot_plan.png", runner.world(), result.trajectory);
  std::ostringstream events;
  for (const auto& e : result.events) events << std::fixed << std::setprecision(6) << drivers::ns_to_seconds(e.stamp_ns) << " " << e.text << "\n";
  for (const auto& a : result.assertions) {
    if (!a.passed) events << std::fixed << std::setprecision(6) << drivers::ns_to_seconds(std::max<drivers::TimeNs>(a.at_ns, 0))
                          << " assertion failed: " << a.kind << " (line " << a.line << "): " << a.message << "\n";
  }
  write_file(dir / "events.log", events.str());
  if (options.step_hashes) {
    std::ostringstream hashes;
    for (auto h : result.step_hashes) hashes << sim::hash_hex(h) << "\n";
    write_file(dir / "step_hashes.txt", hashes.str());
  }
  return record;
}

nlohmann::json run_json(const RunRecord& r, const RunOptions& options) {
  const sim::RunResult& result = r.result;
  const double sim_s = drivers::ns_to_seconds(result.sim_time_ns);
  nlohmann::json j;
  j["seed"] = result.seed;
  j["passed"] = result.passed;
  j["failures"] = result.failures;
  j["assertions"] = nlohmann::json::array();
  for (const auto& a : result.assertions) j["assertions"].push_back(assertion_json(a));
  j["snapshots"] = nlohmann::json::array();
  for (const auto& s : result.snapshots) {
    j["snapshots"].push_back({{"name", s.name}, {"t_s", drivers::ns_to_seconds(s.stamp_ns)}, {"file", s.file}});
  }
  j["state_hash"] = sim::hash_hex(result.final_hash);
  j["steps"] = result.steps;
  j["sensor_hash"] = sim::hash_hex(result.sensor_hash);
  j["laser_scans"] = result.laser_scans;
  j["stereo_frames"] = result.stereo_frames;
  j["threads"] = options.threads;
  j["touched"] = result.touched;
  j["goal_time_s"] = result.goal_time_ns >= 0 ? nlohmann::json(drivers::ns_to_seconds(result.goal_time_ns)) : nlohmann::json(nullptr);
  j["sim_time_s"] = sim_s;
  j["wall_time_s"] = r.wall_s;
  j["real_time_factor"] = r.wall_s > 0 ? sim_s / r.wall_s : 0.0;
  return j;
}

// Camera names are the renderer's, which the simulator's loader does not know.
void check_cameras(const sim::Scenario& scenario) {
  const auto& names = render::camera_names();
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  const auto check = [&](const std::string& camera, int line, const std::string& field) {
    if (std::find(names.begin(), names.end(), camera) == names.end()) {
      throw config::LoadError(scenario.source.string(), line, field, "expected a camera (" + known + "), got '" + camera + "'");
    }
  };
  for (std::size_t i = 0; i < scenario.snapshots.size(); ++i) {
    check(scenario.snapshots[i].camera, scenario.snapshots[i].line, "snapshots[" + std::to_string(i) + "].camera");
  }
  for (std::size_t i = 0; i < scenario.assertions.size(); ++i) {
    const sim::Assertion& a = scenario.assertions[i];
    if (const auto* v = std::get_if<sim::Visible>(&a.check)) check(v->camera, a.line, "assertions[" + std::to_string(i) + "]." + a.kind + ".camera");
  }
}

}  // namespace

int run_command(const RunOptions& options) {
  const fs::path scenario_file(options.scenario);
  const fs::path out_dir(options.out_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw config::LoadError(out_dir.string(), 0, "--out", "cannot create the output folder: " + ec.message());
  const sim::Scenario scenario = sim::load_scenario(scenario_file, make_resolver(options.package_path, scenario_file));
  check_cameras(scenario);

  std::vector<RunRecord> runs;
  nlohmann::json summary;
  bool passed = true;
  if (!scenario.trials) {
    runs.push_back(run_once(scenario, std::nullopt, out_dir, options));
    summary = run_json(runs.back(), options);
    passed = runs.back().result.passed;
  } else {
    // The second paper's Table 3: success rate and execution time over seeds.
    sim::StateHasher all;
    nlohmann::json trials = nlohmann::json::array();
    std::vector<double> times;
    double sim_s = 0, wall_s = 0;
    for (const std::uint64_t seed : scenario.trials->seeds) {
      runs.push_back(run_once(scenario, seed, out_dir / ("seed_" + std::to_string(seed)), options));
      const sim::RunResult& r = runs.back().result;
      all.add(r.final_hash);
      trials.push_back(run_json(runs.back(), options));
      if (r.passed) times.push_back(drivers::ns_to_seconds(r.goal_time_ns >= 0 ? r.goal_time_ns : r.sim_time_ns));
      sim_s += drivers::ns_to_seconds(r.sim_time_ns);
      wall_s += runs.back().wall_s;
    }
    const double n = static_cast<double>(runs.size());
    const double rate = static_cast<double>(times.size()) / n;
    double mean = 0, var = 0;
    for (double t : times) mean += t / static_cast<double>(times.size());
    for (double t : times) var += (t - mean) * (t - mean) / std::max<double>(1.0, static_cast<double>(times.size()) - 1.0);
    passed = rate + 1e-12 >= scenario.trials->min_success_rate;
    summary["trials"] = trials;
    summary["table3"] = {{"trials", runs.size()},
                         {"success_rate", rate},
                         {"execution_time_mean_s", times.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean)},
                         {"execution_time_stddev_s", times.size() < 2 ? nlohmann::json(nullptr) : nlohmann::json(std::sqrt(var))},
                         {"min_success_rate", scenario.trials->min_success_rate}};
    summary["passed"] = passed;
    std::vector<std::string> failures;
    if (!passed) failures.push_back("success rate " + std::to_string(rate) + " below min_success_rate " + std::to_string(scenario.trials->min_success_rate));
    for (const auto& r : runs) {
      for (const auto& f : r.result.failures) failures.push_back("seed " + std::to_string(r.result.seed) + ": " + f);
    }
    summary["failures"] = failures;
    summary["state_hash"] = sim::hash_hex(all.value());  // over every trial's final hash, in seed order
    summary["sim_time_s"] = sim_s;
    summary["wall_time_s"] = wall_s;
    summary["real_time_factor"] = wall_s > 0 ? sim_s / wall_s : 0.0;
  }
  summary["scenario"] = scenario.name;
  summary["family"] = scenario.family;
  summary["source"] = scenario.source.string();
  write_file(out_dir / "summary.json", summary.dump(2) + "\n");
  write_file(out_dir / "junit.xml", junit_xml(scenario, runs, passed));

  std::cout << "nodsim: " << scenario.name << ": " << (passed ? "passed" : "FAILED") << ", "
            << summary["sim_time_s"].get<double>() << " s simulated in " << std::setprecision(3)
            << summary["wall_time_s"].get<double>() << " s, state_hash " << summary["state_hash"].get<std::string>() << "\n";
  if (scenario.trials) {
    const auto& t = summary["table3"];
    std::cout << "  trials " << t["trials"] << ", success rate " << t["success_rate"] << ", execution time mean "
              << t["execution_time_mean_s"] << " s, stddev " << t["execution_time_stddev_s"] << " s\n";
  }
  for (const auto& f : summary["failures"]) std::cout << "  " << f.get<std::string>() << "\n";
  std::cout << "nodsim: outputs in " << fs::weakly_canonical(out_dir).string() << "\n";
  return passed ? kPassed : kFailed;
}

}  // namespace apps
