#pragma once
// Where a run's wall time goes (nodsim run --profile, profile.json): each
// scheduler client's ticks (physics, sensors, stereo, stack, assertions,
// snapshots, ...) and the phases around them (loading the scenario,
// building the world, writing the outputs). apps reads the clock; the
// simulator only tells the profiler when a client starts and ends.
#include <chrono>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scheduler.h"

namespace apps {

class RunProfile {
 public:
  using Clock = std::chrono::steady_clock;

  // Times every client's ticks; the profile must outlive the run.
  sim::Scheduler::Observer observer();
  void add_phase(const std::string& name, double seconds);
  // {"phases_s": {name: s}, "clients": {name: {"s", "ticks"}}, "total_s"}
  nlohmann::json json() const;

 private:
  struct ClientTime {
    double seconds = 0.0;
    std::int64_t ticks = 0;
    Clock::time_point started;
  };
  std::map<std::string, ClientTime> clients_;
  std::vector<std::pair<std::string, double>> phases_;
};

// Seconds since `start`.
inline double seconds_since(RunProfile::Clock::time_point start) {
  return std::chrono::duration<double>(RunProfile::Clock::now() - start).count();
}

}  // namespace apps
