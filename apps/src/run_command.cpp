#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "package_roots.h"
#include "plan_view.h"
#include "stack_attachment.h"
#include "config/load_error.h"
#include "sim/runner.h"
#include "sim/state_hasher.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

// Writes through a temporary file and a rename, so a reader never sees half
// a file and an earlier complete output survives a crash mid-write.
void write_file(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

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

}  // namespace

int run_command(const RunOptions& options) {
  const fs::path scenario_file(options.scenario);
  const fs::path out_dir(options.out_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw config::LoadError(out_dir.string(), 0, "--out", "cannot create the output folder: " + ec.message());

  const sim::Scenario scenario = sim::load_scenario(scenario_file, make_resolver(options.package_path, scenario_file));
  sim::RunOptions run_options;
  run_options.record_step_hashes = options.step_hashes;
  run_options.threads = options.threads;
  std::unique_ptr<stack::ReactiveStack> stack;
  if (scenario.stack) run_options.attach_stack = attach_stack(*scenario.stack, &stack);

  sim::ScenarioRunner runner(scenario, run_options);
  const auto wall_start = std::chrono::steady_clock::now();
  const sim::RunResult& result = runner.run();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double sim_s = drivers::ns_to_seconds(result.sim_time_ns);

  write_file(out_dir / "trajectory.csv", trajectory_csv(result));
  write_plan_view_png(out_dir / "snapshot_plan.png", runner.world(), result.trajectory);
  std::ostringstream events;
  for (const auto& e : result.events) events << std::fixed << std::setprecision(6) << drivers::ns_to_seconds(e.stamp_ns) << " " << e.text << "\n";
  write_file(out_dir / "events.log", events.str());
  if (options.step_hashes) {
    std::ostringstream hashes;
    for (auto h : result.step_hashes) hashes << sim::hash_hex(h) << "\n";
    write_file(out_dir / "step_hashes.txt", hashes.str());
  }
  nlohmann::json summary;
  summary["scenario"] = scenario.name;
  summary["source"] = scenario.source.string();
  summary["seed"] = scenario.seed;
  summary["passed"] = result.passed;
  summary["failures"] = result.failures;
  summary["state_hash"] = sim::hash_hex(result.final_hash);
  summary["steps"] = result.steps;
  summary["sensor_hash"] = sim::hash_hex(result.sensor_hash);
  summary["laser_scans"] = result.laser_scans;
  summary["stereo_frames"] = result.stereo_frames;
  summary["threads"] = options.threads;
  summary["touched"] = result.touched;
  summary["sim_time_s"] = sim_s;
  summary["wall_time_s"] = wall_s;
  summary["real_time_factor"] = wall_s > 0 ? sim_s / wall_s : 0.0;
  write_file(out_dir / "summary.json", summary.dump(2) + "\n");

  std::cout << "nodsim: " << scenario.name << ": " << (result.passed ? "passed" : "FAILED") << ", " << sim_s
            << " s simulated in " << std::setprecision(3) << wall_s << " s, state_hash " << sim::hash_hex(result.final_hash)
            << "\n";
  for (const auto& f : result.failures) std::cout << "  " << f << "\n";
  std::cout << "nodsim: outputs in " << fs::weakly_canonical(out_dir).string() << "\n";
  return result.passed ? kPassed : kFailed;
}

}  // namespace apps
