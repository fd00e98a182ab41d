#include "sweep_slurm.h"

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "apps/output_files.h"
#include "apps/sweep_results.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs a command line through the shell; its stdout, and its exit code in *code.
std::string capture(const std::vector<std::string>& argv, int* code) {
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + quoted(a);
  line += " 2>&1";
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + argv.front());
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int status = pclose(pipe);
  *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

bool job_alive(const std::string& job) {
  int code = 0;
  const std::string out = capture({"squeue", "-h", "-j", job, "-o", "%i"}, &code);
  return code == 0 && out.find_first_not_of(" \n") != std::string::npos;
}

// The array task's script: its line of the chunks file is its runs.
std::string task_script(const SweepOptions& options, const fs::path& chunks, const std::string& exe) {
  std::string s = "#!/bin/bash\n# nodsim sweep: one array task, written by the sweep that submitted it.\nset -euo pipefail\n";
  s += "runs=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + quoted(chunks.string()) + ")\n";
  s += "exec " + quoted(exe) + " sweep " + quoted(options.sweep) + " --out " + quoted(options.out_dir) + " --only-runs \"$runs\" -j 1 --retries " +
       std::to_string(options.retries);
  for (const auto& p : options.package_path) s += " --package-path " + quoted(p);
  return s + "\n";
}

std::string submit(const SweepPlan& plan, const SweepOptions& options, const fs::path& slurm_dir, int round,
                   const std::vector<std::vector<std::size_t>>& chunks, const std::string& exe) {
  const fs::path chunks_file = slurm_dir / ("round_" + std::to_string(round) + "_runs.txt");
  std::string lines;
  for (const auto& c : chunks) {
    std::string l;
    for (const std::size_t i : c) l += (l.empty() ? "" : ",") + std::to_string(i);
    lines += l + "\n";
  }
  write_file(chunks_file, lines);
  const fs::path script = slurm_dir / ("round_" + std::to_string(round) + ".sh");
  write_file(script, task_script(options, chunks_file, exe));
  std::vector<std::string> argv = {"sbatch", "--parsable", "--array=0-" + std::to_string(chunks.size() - 1), "--job-name=nodsim-" + plan.name,
                                   "--chdir=" + fs::current_path().string(), "--cpus-per-task=1",
                                   "--output=" + (slurm_dir / ("round_" + std::to_string(round) + "_task_%a.log")).string()};
  if (!options.partition.empty()) argv.push_back("--partition=" + options.partition);
  if (!options.time_limit.empty()) argv.push_back("--time=" + options.time_limit);
  if (!options.memory.empty()) argv.push_back("--mem=" + options.memory);
  argv.push_back(script.string());
  int code = 0;
  std::string out = capture(argv, &code);
  if (code != 0) throw std::runtime_error("sbatch refused the sweep's job array (exit " + std::to_string(code) + "): " + out);
  const std::string job = out.substr(0, out.find_first_of(";\n"));
  write_file(slurm_dir / "active_job", job + "\n");
  std::cout << "nodsim: sweep " << plan.name << ": submitted job array " << job << " (" << chunks.size() << " tasks)\n" << std::flush;
  return job;
}

// Until the job leaves the queue: each run.json of `mine` as it appears.
void follow(const SweepPlan& plan, const std::vector<SweepRun>& runs, const fs::path& out, const std::string& job,
            const std::vector<std::size_t>& mine, std::vector<nlohmann::json>& records, Progress& progress) {
  for (bool alive = true; alive;) {
    alive = job_alive(job);
    bool changed = false;
    for (const std::size_t i : mine) {
      if (!records[i].is_null()) continue;
      if (nlohmann::json r = load_run_record(plan, runs[i], out); !r.is_null()) {
        records[i] = std::move(r);
        progress.finished(records[i]["outcome"].get<std::string>());
        changed = true;
      }
    }
    if (changed) write_sweep_results(plan, out, records);
    if (alive) std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

}  // namespace

void run_on_slurm(const SweepPlan& plan, const std::vector<SweepRun>& runs, const SweepOptions& options, const fs::path& out,
                  const std::string& nodsim_executable, std::vector<std::size_t> todo, std::vector<nlohmann::json>& records,
                  Progress& progress) {
  const fs::path slurm_dir = out / "slurm";
  fs::create_directories(slurm_dir);
  int round = 0;  // numbered after an earlier start's, whose scripts and logs stay
  while (fs::exists(slurm_dir / ("round_" + std::to_string(round) + ".sh"))) ++round;
  if (std::ifstream in(slurm_dir / "active_job"); in) {
    std::string job;
    std::getline(in, job);
    if (!job.empty() && job_alive(job)) {
      // A killed sweep's array still runs: its runs are not to start twice.
      std::cout << "nodsim: sweep " << plan.name << ": waiting for job array " << job << " of an earlier start\n" << std::flush;
      follow(plan, runs, out, job, todo, records, progress);
      todo = still_to_do(todo, records);
    }
  }
  const std::size_t chunk = static_cast<std::size_t>(options.chunk > 0 ? options.chunk : 10);
  for (int attempt = 0; !todo.empty() && attempt <= options.retries; ++attempt, ++round) {
    std::vector<std::vector<std::size_t>> chunks;
    for (std::size_t k = 0; k < todo.size(); k += chunk) {
      chunks.emplace_back(todo.begin() + static_cast<std::ptrdiff_t>(k), todo.begin() + static_cast<std::ptrdiff_t>(std::min(todo.size(), k + chunk)));
    }
    const std::string job = submit(plan, options, slurm_dir, round, chunks, nodsim_executable);
    follow(plan, runs, out, job, todo, records, progress);
    todo = still_to_do(todo, records);
  }
  // What no submission finished is an error of the sweep's, recorded as
  // such (the task's own run.json when it wrote one).
  for (const std::size_t i : todo) {
    std::ifstream in(out / "runs" / runs[i].id / "run.json");
    nlohmann::json r = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    if (!r.is_object()) {
      r = run_record(plan, runs[i], -1, 0, options.retries + 1, 0.0, out / "runs" / runs[i].id);
      r["exit_code"] = nullptr;
      r["error"] = "no result after " + std::to_string(options.retries + 1) + " Slurm submissions (task logs in " + slurm_dir.string() + ")";
    }
    records[i] = r;
    progress.finished("error");
  }
  write_sweep_results(plan, out, records);
  fs::remove(slurm_dir / "active_job");
}

}  // namespace apps
