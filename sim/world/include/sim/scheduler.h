#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <deque>

#include "drivers/sim_time.h"

namespace sim {

// One call of a client: the sim time it runs at and which of its ticks it is.
struct Tick {
  drivers::TimeNs now_ns = 0;  // sim time of this tick (ns)
  std::int64_t index = 0;      // 0 for the client's first tick
};

// Runs clients (physics, sensors, the stack, scripted events) at exact sim
// times. A periodic client's k-th tick is at phase + k * period, computed by
// multiplication, so a 13.32 ms laser never drifts against a 1 ms physics
// step. Ticks at the same time run in registration order: register physics
// first and every other client at time t sees the world as stepped to t.
class Scheduler {
 public:
  using Callback = std::function<void(const Tick&)>;
  // Told before (started) and after each callback, with the client's name:
  // what a profiler outside the simulator times (the simulator reads no
  // clock). Empty by default; it must not change the run.
  using Observer = std::function<void(const std::string& client, bool started)>;
  void set_observer(Observer observer) { observer_ = std::move(observer); }

  void add_periodic(std::string name, drivers::TimeNs period_ns, drivers::TimeNs phase_ns, Callback callback);
  void add_once(std::string name, drivers::TimeNs at_ns, Callback callback);

  // Runs, in time order, every tick at or before end_ns.
  void run_until(drivers::TimeNs end_ns);
  drivers::TimeNs now_ns() const { return now_ns_; }

 private:
  struct Client {
    std::string name;
    drivers::TimeNs period_ns = 0;  // 0 for a one-shot client
    drivers::TimeNs phase_ns = 0;
    std::int64_t next_index = 0;
    bool done = false;
    Callback callback;
    drivers::TimeNs next_ns() const { return phase_ns + next_index * period_ns; }
  };
  std::deque<Client> clients_;  // a deque: clients added from a callback move none
  Observer observer_;
  drivers::TimeNs now_ns_ = 0;
};

}  // namespace sim
