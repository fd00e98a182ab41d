#include "apps/run_profile.h"

namespace apps {

sim::Scheduler::Observer RunProfile::observer() {
  return [this](const std::string& client, bool started) {
    ClientTime& c = clients_[client];
    if (started) {
      c.started = Clock::now();
      return;
    }
    c.seconds += seconds_since(c.started);
    ++c.ticks;
  };
}

void RunProfile::add_phase(const std::string& name, double seconds) { phases_.emplace_back(name, seconds); }

nlohmann::json RunProfile::json() const {
  nlohmann::json j;
  double total = 0.0;
  j["phases_s"] = nlohmann::json::object();
  for (const auto& [name, s] : phases_) {
    j["phases_s"][name] = s;
    total += s;
  }
  j["clients"] = nlohmann::json::object();
  for (const auto& [name, c] : clients_) j["clients"][name] = {{"s", c.seconds}, {"ticks", c.ticks}};
  j["total_s"] = total;
  return j;
}

}  // namespace apps
