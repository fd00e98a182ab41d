// `nodsim sweep`: every run of a sweep file, as `nodsim run` would run it,
// in -j worker processes forked from the sweep that run one run after
// another (a crash takes one run and its worker, not the sweep), or with
// --process-per-run each in a fork of its own. Resumable: a run is done
// when its run.json exists (written last, through a rename), so a sweep
// killed at any moment and started again with the same command runs only
// what is missing.
#include <sys/mman.h>
#include <sys/prctl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <deque>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <exception>
#include <functional>
#include <future>
#include <map>
#include <optional>
#include <thread>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "apps/output_files.h"
#include "apps/package_roots.h"
#include "apps/renderer_pool.h"
#include "apps/sweep_plan.h"
#include "apps/sweep_results.h"
#include "sweep_progress.h"
#include "sweep_slurm.h"
#include "config/load_error.h"
#include "sim/scenario.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace apps {
namespace {

// One PATH=VALUE against a scenario, loaded as `nodsim run --set` would
// load it; an error names the sweep file's line for the parameter.
void validate_one(const SweepPlan& plan, const fs::path& scenario, const sim::PackageResolver& resolver, const std::string& path,
                  const std::string& value, int line, const std::string& field) {
  try {
    (void)sim::load_scenario(scenario, resolver, {{path, value, ""}});
  } catch (const config::LoadError& e) {
    throw config::LoadError(plan.file.string(), line, field + " (" + path + "=" + value + ")",
                            "in " + scenario.filename().string() + ": " + e.message() + (e.field().empty() ? "" : " (field " + e.field() + ")"));
  }
}

// Each parameter value (and each sampled range's ends) against each
// scenario: a bad path or value fails here, before any run.
void validate_overrides(const SweepPlan& plan, const SweepOptions& options, const std::shared_ptr<sim::MeshCache>& meshes) {
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    const fs::path& file = plan.scenarios[s];
    const sim::PackageResolver resolver = make_resolver(options.package_path, file, meshes);
    try {
      (void)sim::load_scenario(file, resolver, {});
    } catch (const config::LoadError& e) {
      throw config::LoadError(plan.file.string(), plan.scenario_lines[s], "scenarios[" + std::to_string(s) + "]", e.what());
    }
    for (std::size_t k = 0; k < plan.parameters.size(); ++k) {
      const SweepParameter& p = plan.parameters[k];
      for (const std::string& v : p.values) validate_one(plan, file, resolver, p.path, v, p.line, "parameters[" + std::to_string(k) + "]");
    }
    if (!plan.samples) continue;
    for (std::size_t k = 0; k < plan.samples->paths.size(); ++k) {
      const auto [lo, hi] = plan.samples->ranges[k];
      for (const double v : {lo, hi}) {
        validate_one(plan, file, resolver, plan.samples->paths[k], nlohmann::json(v).dump(), plan.samples->line,
                     "samples.parameters[" + std::to_string(k) + "]");
      }
    }
  }
}

// DIR/sweep.json ties DIR to one sweep file's content.
void claim_out_dir(const SweepPlan& plan, const fs::path& dir, bool force, std::size_t runs) {
  fs::create_directories(dir / "runs");
  const fs::path marker = dir / "sweep.json";
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(plan.content_hash));
  if (std::ifstream in(marker); in && !force) {
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || j.value("sweep_hash", "") != hash) {
      throw config::LoadError(plan.file.string(), 0, "",
                              "the sweep file changed since " + dir.string() + " was made by it (" + marker.string() +
                                  "): use a new --out, or --force to run the changed sweep into it (finished runs are kept)");
    }
  }
  write_file(marker, nlohmann::json{{"sweep", fs::absolute(plan.file).string()}, {"sweep_hash", hash}, {"runs", runs}}.dump(2) + "\n");
}

struct Child {
  std::size_t run = 0;
  int attempt = 1;
  Clock::time_point started;
};

// An array task's sweep was validated by the one that submitted it: it only
// loads each scenario once, so that the runs it forks find the meshes
// loaded. A scenario that does not load is for its runs to report.
void warm_meshes(const SweepPlan& plan, const SweepOptions& options, const std::shared_ptr<sim::MeshCache>& meshes) {
  for (const fs::path& file : plan.scenarios) {
    const sim::PackageResolver resolver = make_resolver(options.package_path, file, meshes);
    try {
      (void)sim::load_scenario(file, resolver, {});
    } catch (const config::LoadError&) {
    }
  }
}

// The first scenario, loaded into the meshes the runs inherit; none when it
// does not load (its runs will say why).
std::optional<sim::Scenario> first_scenario(const SweepPlan& plan, const SweepOptions& options,
                                            const std::shared_ptr<sim::MeshCache>& meshes) {
  if (plan.scenarios.empty()) return std::nullopt;
  const sim::PackageResolver resolver = make_resolver(options.package_path, plan.scenarios.front(), meshes);
  try {
    return sim::load_scenario(plan.scenarios.front(), resolver, {});
  } catch (const config::LoadError&) {
    return std::nullopt;
  }
}

// Renderers made and warmed up on `scenario`'s world, for runs forked from
// this process (`for_forks`) or run in it; none when nothing can render
// here (libOSMesa missing): the runs that need pictures will say why.
std::shared_ptr<RendererPool> warm_renderers(const sim::Scenario& scenario, bool for_forks) {
  try {
    auto pool = std::make_shared<RendererPool>();
    if (for_forks) {
      warm_up_for_forks(pool.get(), scenario);
    } else {
      warm_up(pool.get(), scenario);
    }
    return pool;
  } catch (const std::exception&) {
    return nullptr;
  }
}

// What the sweep's process prepares for its runs before the first fork.
struct Prepared {
  // --process-per-run: warmed up here, before the forks; null when none
  // could be (nothing to run, no first scenario, no libOSMesa) or when
  // each worker warms up its own.
  std::shared_ptr<RendererPool> renderers;
  // What each worker warms its renderers up on: the first scenario, loaded.
  std::optional<sim::Scenario> first;
};

// What must come before the first run, at once: the checks (`check`:
// validation, or an array task's mesh loading) on a second thread, and on
// this one the first scenario loaded and, for runs forked one by one
// (--process-per-run), the renderers they fork with (about a quarter of a
// second of OSMesa's context and llvmpipe's shaders, Mesa's shader cache
// being off in a process that forks after drawing). Workers warm up their
// own renderers, at once, with the cache: 0.2 s less of the sweep's start
// in which all cores but one would wait (issue 14). The first scenario is
// loaded before the checks start, into the mesh cache they then go on
// filling (MeshCache is not shared across threads: the warm-up only uses
// the loaded scenario). Both threads are joined before anything forks: the
// sweep's process forks with no thread running.
Prepared check_while_warming(const std::function<void()>& check, bool warm, bool forks_per_run, const SweepPlan& plan,
                             const SweepOptions& options, const std::shared_ptr<sim::MeshCache>& meshes) {
  if (!warm) {
    check();
    return {};
  }
  // Before the thread: setenv must not race it.
  if (forks_per_run) {
    set_single_threaded_rendering();
  } else {
    draw_on_calling_thread();
  }
  // The thread opens libOSMesa (~50 ms of symbol relocation, which every
  // fork then finds done) while this one loads the first scenario; once
  // that is loaded it checks the rest, while this one warms the renderers up.
  std::promise<void> loaded;
  std::future<void> first_loaded = loaded.get_future();
  bool signalled = false;
  const auto signal = [&] {
    if (!signalled) loaded.set_value();
    signalled = true;
  };
  std::exception_ptr failed;
  std::thread checking([&] {
    try {
      render::load_renderer_library();
    } catch (const std::exception&) {
      // The warm-up finds it missing too, and the runs that draw say why.
    }
    first_loaded.wait();
    try {
      check();
    } catch (...) {
      failed = std::current_exception();
    }
  });
  Prepared prepared;
  try {
    prepared.first = first_scenario(plan, options, meshes);
    signal();
    if (prepared.first && forks_per_run) prepared.renderers = warm_renderers(*prepared.first, true);
  } catch (...) {
    signal();
    checking.join();
    throw;
  }
  checking.join();
  if (failed) std::rethrow_exception(failed);
  return prepared;
}

// A run in a forked child of the sweep, without exec: the sweep's process
// has loaded every library already (OSMesa with LLVM, PCL, Embree), which
// was about 0.2 s of a 0.5 s reactive run. Still a process of its own, so a
// run that crashes takes only itself down and nothing it changes reaches the
// next; the sweep's process runs no threads, so the fork copies no lock
// held. As `nodsim run` would: its stdout and stderr in run.log, its exit
// code the same (exit_code_of, as main() has it).
//
// Nearly all of a forked run's page faults (2,570 of 3,050 in the cans
// crossing the path) were its first writes to the heap it inherited, each
// a copy-on-write fault at ~12 us in this VM: a tenth of the run. Breaking
// the sharing of the whole heap in one call costs ~4 us a page (the pages it
// would not have written included), so the run starts with it.
void populate_heap() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.size() < 6 || line.compare(line.size() - 6, 6, "[heap]") != 0) continue;
    const std::uintptr_t start = std::stoull(line.substr(0, line.find('-')), nullptr, 16);
    const std::uintptr_t end = std::stoull(line.substr(line.find('-') + 1), nullptr, 16);
    // Older kernels (before 5.14) refuse the advice: the run faults as before.
    (void)madvise(reinterpret_cast<void*>(start), end - start, MADV_POPULATE_WRITE);
  }
}

// Standard output and error to `log` (a run's run.log).
void output_to(const fs::path& log) {
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
}

// One run as `nodsim run` would end it: its exit code, everything it printed flushed.
int run_one(const RunOptions& run) {
  const int code = exit_code_of([&run] { return run_command(run); });
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  return code;
}

[[noreturn]] void run_in_child(const RunOptions& run) {
  populate_heap();
  _exit(run_one(run));
}

// The child dies with the sweep (a killed sweep leaves no orphan writing
// into a folder the resumed one clears).
pid_t spawn(const RunOptions& run, const fs::path& log) {
  const pid_t parent = getpid();
  std::cout.flush();  // what the sweep printed is not printed again by the child
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start a run: fork failed (" + std::string(std::strerror(errno)) + ")");
  if (pid != 0) return pid;
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  output_to(log);
  run_in_child(run);
}

// What `nodsim run SCENARIO --out DIR --threads 1 --seed S --set PATH=VALUE...` would be given.
RunOptions run_options(const SweepPlan& plan, const SweepRun& run, const fs::path& dir, const SweepOptions& options,
                       std::shared_ptr<sim::MeshCache> meshes, const std::shared_ptr<RendererPool>& renderers) {
  RunOptions r;
  r.meshes = std::move(meshes);
  r.renderers = renderers;
  r.scenario = plan.scenarios[run.scenario].string();
  r.out_dir = dir.string();
  r.threads = 1;
  r.seed = run.seed;
  r.set = run.overrides;
  r.package_path = options.package_path;
  r.profile = options.profile;
  return r;
}


// The whole of n bytes through `io` (read or write) on a pipe: a signal
// may cut a call short, and a call may move only part of them.
template <class Io, class Byte>
bool whole(Io io, int fd, Byte* p, std::size_t n) {
  while (n > 0) {
    const ssize_t moved = io(fd, p, n);
    if (moved < 0 && errno == EINTR) continue;
    if (moved <= 0) return false;
    p += moved;
    n -= static_cast<std::size_t>(moved);
  }
  return true;
}
bool read_all(int fd, void* data, std::size_t n) { return whole(::read, fd, static_cast<char*>(data), n); }
bool write_all(int fd, const void* data, std::size_t n) { return whole(::write, fd, static_cast<const char*>(data), n); }

// A waited-for process's exit code (-1 when a signal ended it) and signal (0 if none).
void exit_of(int status, int* code, int* sig) {
  *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  *sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

struct Pool {
  const SweepPlan& plan;
  const std::vector<SweepRun>& runs;
  const SweepOptions& options;
  const fs::path out;
  std::vector<nlohmann::json>& records;  // by run index; null: not done
  Progress& progress;
  std::shared_ptr<sim::MeshCache> meshes;  // filled before the first fork: every run inherits it
  std::shared_ptr<RendererPool> renderers;  // --process-per-run's, warmed up before the first fork; otherwise null
  const std::optional<sim::Scenario>& first;  // what a worker warms its own renderers up on; none: it does not

  fs::path dir(std::size_t i) const { return out / "runs" / runs[i].id; }
  bool worker = false;  // an array task's: the sweep that submitted it keeps the results
  // The aggregates hold every finished run; rewriting them after each run
  // cost 4 ms of the sweep's core per run with 40 rows (nlohmann's dump of
  // all of them), and grows with the sweep: so at most once a second, and
  // when the last run is in. Nothing is lost by the wait: run.json, written
  // first, is what a resumed sweep reads.
  Clock::time_point results_written{};
  void write_results() {
    if (worker) return;
    write_sweep_results(plan, out, records);
    results_written = Clock::now();
  }
  void write_results_now_and_then(bool last) {
    if (last || Clock::now() - results_written >= std::chrono::seconds(1)) write_results();
  }
  // A crash or an exit 3 (or worse) with attempts left: the run runs again.
  bool runs_again(const Child& c, int code, int sig) const {
    const bool crashed = sig != 0 || code == kInternalError || code > kInternalError;
    return crashed && c.attempt <= options.retries;
  }
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  // A run that is done: its record, run.json, the aggregates now and then,
  // the progress. `last`: no run is left to finish.
  void record(const Child& c, int code, int sig, double wall_s, bool last) {
    records[c.run] = run_record(plan, runs[c.run], code, sig, c.attempt, wall_s, dir(c.run));
    write_file(dir(c.run) / "run.json", records[c.run].dump(2) + "\n");
    write_results_now_and_then(last);
    progress.finished(records[c.run]["outcome"].get<std::string>());
  }
  pid_t start(std::size_t i) const {
    fs::remove_all(dir(i));  // what a killed attempt left
    fs::create_directories(dir(i));
    return spawn(run_options(plan, runs[i], dir(i), options, meshes, renderers), dir(i) / "run.log");
  }
  // A worker: a fork of the sweep that runs runs one after another, each
  // as run_in_child would, told which by the sweep over a pipe and
  // answering with the exit code. A fork per run cost each run its fork,
  // the break of the inherited heap (17 ms), its page faults and its exit:
  // a 40-run sweep of 5 s runs took 6.8 s at -j 1 that way and 4.9 s in one
  // worker, the same state hashes and pictures byte for byte
  // (cli.sweep_workers_same_as_process_per_run). What a run leaves in the
  // process (caches, the renderers' GL state) reaches the next run in its
  // worker, so that test holds every output to a fresh fork's; a run that
  // exits 3 ends its worker, and one that crashes takes it down with it:
  // both are recorded (and retried) as before, and a new worker takes the
  // next run.
  struct Worker {
    pid_t pid = -1;
    int to = -1, from = -1;        // the sweep's ends of the two pipes
    std::optional<Child> job;      // the run it is running
    int runs = 0;                  // runs given to it
    bool ready = false;            // its renderers warmed up: it takes runs
  };
  // What a worker says once its renderers are warmed up (not an exit code).
  static constexpr std::int32_t kWorkerReady = -1000;
  // Each worker warms up its own renderers, with Mesa's shader cache (it
  // never forks), before it says it is ready: its first run's wall time is
  // a run's, and the workers warm up side by side rather than the sweep
  // alone before the first fork (0.19 s of llvmpipe compiling shaders
  // without the cache, about 0.04 s with it).
  std::shared_ptr<RendererPool> own_renderers() const {
    if (renderers || !first) return renderers;
    return warm_renderers(*first, false);
  }
  // A worker's memory grows by ~0.25 MB a run (what the libraries keep,
  // fragmentation): after this many it is replaced by a fresh fork.
  static constexpr int kRunsPerWorker = 100;
  [[noreturn]] void worker_loop(int in, int out_fd) const {
    populate_heap();
    const int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, STDOUT_FILENO);  // the warm-up writes to no run's log
    dup2(null_fd, STDERR_FILENO);
    const std::shared_ptr<RendererPool> mine = own_renderers();
    if (!write_all(out_fd, &kWorkerReady, sizeof kWorkerReady)) _exit(0);
    for (;;) {
      std::uint64_t i = 0;
      if (!read_all(in, &i, sizeof i)) _exit(0);  // the sweep has no more runs for it
      output_to(dir(i) / "run.log");
      const std::int32_t code = run_one(run_options(plan, runs[i], dir(i), options, meshes, mine));
      dup2(null_fd, STDOUT_FILENO);  // between runs it writes to no run's log
      dup2(null_fd, STDERR_FILENO);
      if (!write_all(out_fd, &code, sizeof code)) _exit(0);
      if (code != kPassed && code != kFailed) _exit(code);  // after an internal error, a fresh worker
    }
  }
  // `others`: the workers already running, whose pipe ends the new one
  // must not hold (a worker sees its pipe's end only when no process holds
  // the sweep's side open).
  Worker spawn_worker(const std::vector<Worker>& others) const {
    int down[2], up[2];
    if (pipe(down) != 0 || pipe(up) != 0) throw std::runtime_error("cannot start a worker: pipe failed (" + std::string(std::strerror(errno)) + ")");
    const pid_t parent = getpid();
    std::cout.flush();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start a worker: fork failed (" + std::string(std::strerror(errno)) + ")");
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(127);
      close(down[1]);
      close(up[0]);
      for (const Worker& o : others) {
        close(o.to);
        close(o.from);
      }
      worker_loop(down[0], up[1]);
    }
    close(down[0]);
    close(up[1]);
    return Worker{pid, down[1], up[0], std::nullopt};
  }
  void run_all_in_workers(const std::vector<std::size_t>& todo) {
    const std::size_t jobs = static_cast<std::size_t>(options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency()));
    std::signal(SIGPIPE, SIG_IGN);  // a worker that died: its pipe says so as an error, not a signal
    std::vector<Worker> workers;
    std::deque<Child> pending;
    for (const std::size_t i : todo) pending.push_back({i, 1, {}});
    const auto busy = [&] {
      return std::any_of(workers.begin(), workers.end(), [](const Worker& w) { return w.job.has_value(); });
    };
    const auto assign = [&](Worker& w) {
      Child c = pending.front();
      pending.pop_front();
      fs::remove_all(dir(c.run));  // what a killed attempt left
      fs::create_directories(dir(c.run));
      c.started = Clock::now();
      const std::uint64_t i = c.run;
      w.job = c;
      ++w.runs;
      if (!write_all(w.to, &i, sizeof i)) pending.push_front(*w.job), w.job.reset();  // it died: reaped below
    };
    const auto retire = [&](std::size_t k, int* code, int* sig) {
      close(workers[k].to);
      close(workers[k].from);
      int status = 0;
      waitpid(workers[k].pid, &status, 0);
      if (code != nullptr) exit_of(status, code, sig);
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(k));
    };
    while (!pending.empty() || busy()) {
      for (Worker& w : workers) {
        if (w.ready && !w.job && !pending.empty()) assign(w);
      }
      // A worker for each run no worker has yet, up to `jobs`; one that is
      // warming up will take one.
      auto starting = static_cast<std::size_t>(std::count_if(workers.begin(), workers.end(), [](const Worker& w) { return !w.ready; }));
      while (workers.size() < jobs && pending.size() > starting) {
        workers.push_back(spawn_worker(workers));
        ++starting;
      }
      std::vector<pollfd> fds;
      for (const Worker& w : workers) fds.push_back({w.from, POLLIN, 0});
      if (poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error("poll failed while running the sweep");
      }
      for (std::size_t k = fds.size(); k-- > 0;) {
        if (fds[k].revents == 0) continue;
        std::int32_t reported = 0;
        int code = 0, sig = 0;
        if (!workers[k].ready) {
          if (read_all(workers[k].from, &reported, sizeof reported) && reported == kWorkerReady) {
            workers[k].ready = true;
            if (!pending.empty()) assign(workers[k]);
            continue;
          }
          // No run of its own to blame: what kills a warm-up would kill the next.
          retire(k, &code, &sig);
          throw std::runtime_error("a worker died while warming up its renderers (" +
                                   (sig != 0 ? "signal " + std::to_string(sig) : "exit " + std::to_string(code)) + ")");
        }
        const std::optional<Child> job = workers[k].job;
        if (read_all(workers[k].from, &reported, sizeof reported)) {
          code = reported;
          workers[k].job.reset();
          if (code != kPassed && code != kFailed) {
            retire(k, nullptr, nullptr);  // it exits after an internal error
          } else if (workers[k].runs >= kRunsPerWorker) {
            retire(k, nullptr, nullptr);  // it exits when its pipe closes; a fresh one takes the next run
          } else if (!pending.empty()) {
            assign(workers[k]);  // the next run first: the records below need not keep a core idle
          }
        } else {
          retire(k, &code, &sig);  // it died (a crash kills the worker with its run)
          if (sig == 0 && (code == kPassed || code == kFailed)) code = kInternalError;  // it left without answering
        }
        if (!job) continue;
        if (runs_again(*job, code, sig)) {
          pending.push_front({job->run, job->attempt + 1, {}});
          continue;
        }
        record(*job, code, sig, seconds_since(job->started), pending.empty() && !busy());
      }
    }
    // Each exits on its pipe's end; one still warming up has nothing to finish.
    for (const Worker& w : workers) {
      if (!w.ready) kill(w.pid, SIGKILL);
    }
    while (!workers.empty()) retire(workers.size() - 1, nullptr, nullptr);
  }
  void run_all(const std::vector<std::size_t>& todo) {
    if (!options.process_per_run) return run_all_in_workers(todo);
    const std::size_t jobs = static_cast<std::size_t>(options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency()));
    std::map<pid_t, Child> children;
    std::size_t next = 0;
    const auto fill = [&] {
      while (next < todo.size() && children.size() < jobs) {
        const std::size_t i = todo[next++];
        children[start(i)] = {i, 1, Clock::now()};
      }
    };
    while (next < todo.size() || !children.empty()) {
      fill();
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) throw std::runtime_error("waitpid failed while running the sweep");
      const auto it = children.find(pid);
      if (it == children.end()) continue;
      Child c = it->second;
      children.erase(it);
      int code = 0, sig = 0;
      exit_of(status, &code, &sig);
      if (runs_again(c, code, sig)) {
        children[start(c.run)] = {c.run, c.attempt + 1, Clock::now()};
        continue;
      }
      const double wall = seconds_since(c.started);
      fill();  // the next run first: the records below need not keep a core idle
      record(c, code, sig, wall, next == todo.size() && children.empty());
    }
  }
};

// --only-runs "3,4,9": an array task's share of the runs.
std::vector<std::size_t> only_runs(const std::string& list, std::size_t count) {
  std::vector<std::size_t> out;
  std::size_t at = 0;
  while (at < list.size()) {
    const std::size_t end = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, end - at);
    char* stop = nullptr;
    const unsigned long long i = std::strtoull(item.c_str(), &stop, 10);
    if (item.empty() || *stop != '\0' || i >= count) {
      throw config::LoadError("--only-runs " + list, 0, "", "expected run indices below " + std::to_string(count) + ", got '" + item + "'");
    }
    out.push_back(static_cast<std::size_t>(i));
    at = end + 1;
  }
  return out;
}

std::size_t count_outcome(const std::vector<nlohmann::json>& records, const char* outcome) {
  std::size_t n = 0;
  for (const auto& r : records) n += r.is_object() && r["outcome"] == outcome ? 1 : 0;
  return n;
}

// Over the seeds, per scenario and combination: what a sweep over seeds
// is for (Table 3's success rate), before anyone opens results.csv.
void print_success_rates(const SweepPlan& plan, const std::vector<SweepRun>& runs, const std::vector<nlohmann::json>& records) {
  if (plan.seeds.size() < 2) return;
  std::map<std::pair<std::size_t, std::size_t>, std::pair<int, int>> rate;  // (scenario, combination) -> (passed, finished)
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!records[i].is_object()) continue;
    auto& [passed, finished] = rate[{runs[i].scenario, runs[i].combination}];
    passed += records[i]["outcome"] == "passed" ? 1 : 0;
    ++finished;
  }
  for (const auto& [key, value] : rate) {
    const SweepRun& first = *std::find_if(runs.begin(), runs.end(), [&key = key](const SweepRun& r) {
      return r.scenario == key.first && r.combination == key.second;
    });
    std::string overrides;
    for (const auto& o : first.overrides) overrides += " " + o;
    std::cout << "  " << plan.scenarios[key.first].stem().string() << overrides << ": " << value.first << "/" << value.second << " passed\n";
  }
}

}  // namespace

int sweep_command(const SweepOptions& options, const std::string& nodsim_executable) {
  if (options.executor != "local" && options.executor != "slurm") {
    throw config::LoadError("--executor " + options.executor, 0, "", "expected local or slurm");
  }
  const SweepPlan plan = load_sweep(options.sweep, options.max_runs);
  const std::vector<SweepRun> runs = expand_sweep(plan, options.max_runs);
  const fs::path out(options.out_dir);
  const bool worker = !options.only_runs.empty();
  // Filled by validation, before any run is forked: each run inherits the loaded meshes.
  const auto meshes = std::make_shared<sim::MeshCache>();
  if (options.dry_run) {
    validate_overrides(plan, options, meshes);
    for (const SweepRun& r : runs) {
      std::cout << r.id << " seed=" << r.seed;
      for (const auto& o : r.overrides) std::cout << " " << o;
      std::cout << "\n";
    }
    std::cout << "nodsim: sweep " << plan.name << ": " << runs.size() << " runs (dry run: nothing run)\n";
    return kPassed;
  }
  // What is done already (run.json files, only read here: the folder is
  // claimed once the sweep file is checked).
  std::vector<nlohmann::json> records = load_run_records(plan, runs, out);
  std::vector<std::size_t> mine;  // an array task's share, or every run
  if (worker) {
    mine = only_runs(options.only_runs, runs.size());
  } else {
    for (std::size_t i = 0; i < runs.size(); ++i) mine.push_back(i);
  }
  const std::vector<std::size_t> todo = still_to_do(mine, records);
  const bool local = options.executor == "local" || worker;
  const Prepared prepared = check_while_warming(
      [&] {
        if (!worker) {
          validate_overrides(plan, options, meshes);
        } else {  // an array task's sweep was checked by the one that submitted it
          warm_meshes(plan, options, meshes);
        }
      },
      local && !todo.empty(), options.process_per_run, plan, options, meshes);
  if (!worker) claim_out_dir(plan, out, options.force, runs.size());
  const std::size_t done = runs.size() - todo.size();
  std::cout << "nodsim: sweep " << plan.name << ": " << runs.size() << " runs, " << (worker ? todo.size() : done) << (worker ? " in this task" : " already done") << ", "
            << todo.size() << " to run\n"
            << std::flush;
  Progress progress(worker ? todo.size() : runs.size(), worker ? 0 : done);
  if (options.executor == "slurm" && !worker) {
    SweepOptions slurm = options;  // the sweep file's settings where no flag gives one
    if (slurm.partition.empty()) slurm.partition = plan.slurm.partition;
    if (slurm.time_limit.empty()) slurm.time_limit = plan.slurm.time_limit;
    if (slurm.memory.empty()) slurm.memory = plan.slurm.memory;
    if (slurm.chunk == 0) slurm.chunk = plan.slurm.chunk;
    run_on_slurm(plan, runs, slurm, out, nodsim_executable, todo, records, progress);
  } else {
    Pool pool{plan, runs, options, out, records, progress, meshes, prepared.renderers, prepared.first, worker};
    pool.write_results();
    pool.run_all(todo);
  }
  if (worker) return count_outcome(records, "error") > 0 ? kInternalError : kPassed;
  print_success_rates(plan, runs, records);
  const std::size_t failed = count_outcome(records, "failed"), errors = count_outcome(records, "error");
  std::cout << "nodsim: sweep " << plan.name << ": " << count_outcome(records, "passed") << " passed, " << failed << " failed, " << errors
            << " errors; results in " << fs::weakly_canonical(out / "results.csv").string() << "\n";
  return errors > 0 ? kInternalError : kPassed;
}

}  // namespace apps
