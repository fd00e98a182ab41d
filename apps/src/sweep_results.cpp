#include "apps/sweep_results.h"

#include "apps/output_files.h"

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace apps {
namespace {

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

// The last lines of the run's log: what a crash or a bad input said.
std::string log_tail(const fs::path& log, std::size_t max_lines) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    lines.push_back(l);
    if (lines.size() > max_lines) lines.erase(lines.begin());
  }
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string text_of(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

}  // namespace

nlohmann::json run_inputs(const SweepPlan& plan, const SweepRun& run) {
  nlohmann::json j;
  j["id"] = run.id;
  j["scenario"] = plan.scenarios[run.scenario].string();
  j["seed"] = run.seed;
  j["overrides"] = nlohmann::json::object();
  for (const std::string& o : run.overrides) {
    const std::size_t eq = o.find('=');
    j["overrides"][o.substr(0, eq)] = o.substr(eq + 1);
  }
  return j;
}

nlohmann::json run_record(const SweepPlan& plan, const SweepRun& run, int exit_code, int signal, int attempts,
                          double wall_s, const fs::path& run_dir) {
  nlohmann::json j = run_inputs(plan, run);
  j["exit_code"] = signal != 0 ? nlohmann::json(nullptr) : nlohmann::json(exit_code);
  j["signal"] = signal != 0 ? nlohmann::json(signal) : nlohmann::json(nullptr);
  j["outcome"] = signal == 0 && exit_code == 0 ? "passed" : signal == 0 && exit_code == 1 ? "failed" : "error";
  j["attempts"] = attempts;
  j["wall_time_s"] = wall_s;
  j["host"] = host_name();
  j["nodsim_version"] = NODSIM_VERSION;
  j["state_hash"] = nullptr;
  j["sim_time_s"] = nullptr;
  j["failures"] = nlohmann::json::array();
  std::ifstream in(run_dir / "summary.json");
  if (j["outcome"] != "error" && in) {
    const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    if (!s.is_discarded()) {
      j["state_hash"] = s.value("state_hash", "");
      j["sim_time_s"] = s.value("sim_time_s", 0.0);
      j["failures"] = s.value("failures", nlohmann::json::array());
    }
  }
  if (j["outcome"] == "error") j["error"] = log_tail(run_dir / "run.log", 5);
  return j;
}

std::string results_csv(const SweepPlan& plan, const std::vector<nlohmann::json>& records) {
  std::ostringstream out;
  out << "id,scenario,seed";
  const std::vector<std::string> paths = swept_paths(plan);
  for (const std::string& p : paths) out << "," << csv_field(p);
  out << ",outcome,exit_code,attempts,state_hash,sim_time_s,wall_time_s,failures\n";
  for (const nlohmann::json& r : records) {
    out << csv_field(r["id"].get<std::string>()) << "," << csv_field(fs::path(r["scenario"].get<std::string>()).stem().string())
        << "," << r["seed"].get<std::uint64_t>();
    for (const std::string& p : paths) out << "," << csv_field(text_of(r["overrides"].value(p, nlohmann::json())));
    std::string failures = r.contains("error") ? text_of(r["error"]) : "";
    for (const auto& f : r["failures"]) failures += (failures.empty() ? "" : " | ") + f.get<std::string>();
    out << "," << r["outcome"].get<std::string>() << "," << text_of(r["exit_code"]) << "," << r["attempts"] << ","
        << text_of(r["state_hash"]) << "," << text_of(r["sim_time_s"]) << "," << r["wall_time_s"] << "," << csv_field(failures) << "\n";
  }
  return out.str();
}

nlohmann::json results_json(const SweepPlan& plan, const std::vector<nlohmann::json>& records) {
  nlohmann::json j;
  j["sweep"] = plan.file.string();
  j["name"] = plan.name;
  j["parameters"] = nlohmann::json::array();
  for (const SweepParameter& p : plan.parameters) j["parameters"].push_back({{"path", p.path}, {"values", p.values}});
  if (plan.samples) j["samples"] = {{"paths", plan.samples->paths}, {"rows", plan.samples->rows}};
  j["runs"] = records;
  return j;
}

void write_sweep_results(const SweepPlan& plan, const fs::path& out, const std::vector<nlohmann::json>& records) {
  std::vector<nlohmann::json> done;
  for (const auto& r : records) {
    if (!r.is_null()) done.push_back(r);
  }
  write_file(out / "results.csv", results_csv(plan, done));
  write_file(out / "results.json", results_json(plan, done).dump(2) + "\n");
}

std::vector<std::size_t> still_to_do(const std::vector<std::size_t>& runs, const std::vector<nlohmann::json>& records) {
  std::vector<std::size_t> out;
  for (const std::size_t i : runs) {
    if (records[i].is_null()) out.push_back(i);
  }
  return out;
}

nlohmann::json load_run_record(const SweepPlan& plan, const SweepRun& run, const fs::path& out) {
  std::ifstream in(out / "runs" / run.id / "run.json");
  if (!in) return nullptr;
  nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded() || !r.is_object() || r.value("outcome", "") == "error") return nullptr;
  const nlohmann::json expected = run_inputs(plan, run);
  for (const char* key : {"scenario", "seed", "overrides"}) {
    if (r.value(key, nlohmann::json()) != expected[key]) return nullptr;
  }
  return r;
}

std::vector<nlohmann::json> load_run_records(const SweepPlan& plan, const std::vector<SweepRun>& runs, const fs::path& out) {
  std::vector<nlohmann::json> records(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) records[i] = load_run_record(plan, runs[i], out);
  return records;
}

}  // namespace apps
