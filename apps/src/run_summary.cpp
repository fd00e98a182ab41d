#include "apps/run_summary.h"

#include <string>

#include "sim/state_hasher.h"

namespace apps {
namespace {

nlohmann::json seconds_or_null(drivers::TimeNs t_ns) {
  return t_ns >= 0 ? nlohmann::json(drivers::ns_to_seconds(t_ns)) : nlohmann::json(nullptr);
}

nlohmann::json trials_summary_json(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, int threads) {
  sim::StateHasher all;
  nlohmann::json trials = nlohmann::json::array();
  double sim_s = 0, wall_s = 0;
  for (const auto& run : runs) {
    all.add(run.result.final_hash);
    trials.push_back(run_json(run, threads));
    sim_s += drivers::ns_to_seconds(run.result.sim_time_ns);
    wall_s += run.wall_s;
  }
  const TrialStats stats = trial_stats(runs);
  const double min_rate = scenario.trials->min_success_rate;
  const bool passed = meets_min_success_rate(stats.success_rate, min_rate);
  nlohmann::json summary;
  summary["trials"] = trials;
  summary["table3"] = table3_json(stats, min_rate);
  summary["passed"] = passed;
  std::vector<std::string> failures;
  if (!passed) failures.push_back("success rate " + std::to_string(stats.success_rate) + " below min_success_rate " + std::to_string(min_rate));
  for (const auto& r : runs) {
    for (const auto& f : r.result.failures) failures.push_back("seed " + std::to_string(r.result.seed) + ": " + f);
  }
  summary["failures"] = failures;
  summary["state_hash"] = sim::hash_hex(all.value());
  summary["sim_time_s"] = sim_s;
  summary["wall_time_s"] = wall_s;
  summary["real_time_factor"] = wall_s > 0 ? sim_s / wall_s : 0.0;
  return summary;
}

nlohmann::json xy(const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); }

// The geometry a report draws for the assertion (world, m).
nlohmann::json figure_json(const sim::AssertionFigure& f) {
  nlohmann::json j = nlohmann::json::object();
  if (!f.regions.empty()) {
    j["regions_m"] = nlohmann::json::array();
    for (const auto& r : f.regions) {
      nlohmann::json ring = nlohmann::json::array();
      for (const auto& p : r) ring.push_back(xy(p));
      j["regions_m"].push_back(ring);
    }
  }
  if (!f.segments.empty()) {
    j["segments_m"] = nlohmann::json::array();
    for (const auto& s : f.segments) j["segments_m"].push_back({xy(s[0]), xy(s[1])});
  }
  if (!f.circles.empty()) {
    j["circles"] = nlohmann::json::array();
    for (const auto& c : f.circles) {
      nlohmann::json circle = {{"centre_m", xy(c.centre)}, {"radius_m", c.radius_m}};
      if (c.yaw_rad) circle["yaw_rad"] = *c.yaw_rad;
      j["circles"].push_back(circle);
    }
  }
  if (!f.bodies.empty()) j["bodies"] = f.bodies;
  return j;
}

}  // namespace

nlohmann::json assertion_json(const sim::AssertionResult& a) {
  nlohmann::json j;
  j["kind"] = a.kind;
  j["line"] = a.line;
  j["passed"] = a.passed;
  j["message"] = a.message;
  j["t_s"] = seconds_or_null(a.at_ns);
  if (!a.snapshot.empty()) j["snapshot"] = a.snapshot;
  if (!a.figure.empty()) j["figure"] = figure_json(a.figure);
  return j;
}

nlohmann::json run_json(const RunRecord& r, int threads) {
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
  j["command_hash"] = sim::hash_hex(result.command_hash);
  j["commands"] = result.commands;
  j["laser_scans"] = result.laser_scans;
  j["stereo_frames"] = result.stereo_frames;
  j["threads"] = threads;
  j["touched"] = result.touched;
  j["goal_time_s"] = seconds_or_null(result.goal_time_ns);
  j["sim_time_s"] = sim_s;
  j["wall_time_s"] = r.wall_s;
  j["real_time_factor"] = r.wall_s > 0 ? sim_s / r.wall_s : 0.0;
  return j;
}

nlohmann::json table3_json(const TrialStats& stats, double min_success_rate) {
  return {{"trials", stats.trials},
          {"success_rate", stats.success_rate},
          {"execution_time_mean_s", stats.mean_s ? nlohmann::json(*stats.mean_s) : nlohmann::json(nullptr)},
          {"execution_time_stddev_s", stats.stddev_s ? nlohmann::json(*stats.stddev_s) : nlohmann::json(nullptr)},
          {"min_success_rate", min_success_rate}};
}

nlohmann::json summary_json(const sim::Scenario& scenario, const std::vector<RunRecord>& runs, int threads) {
  nlohmann::json summary = scenario.trials ? trials_summary_json(scenario, runs, threads) : run_json(runs.front(), threads);
  summary["scenario"] = scenario.name;
  summary["family"] = scenario.family;
  summary["source"] = scenario.source.string();
  return summary;
}

}  // namespace apps
