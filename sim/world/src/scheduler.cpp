#include "sim/scheduler.h"

#include <stdexcept>

namespace sim {

void Scheduler::add_periodic(std::string name, drivers::TimeNs period_ns, drivers::TimeNs phase_ns,
                             Callback callback) {
  if (period_ns <= 0) throw std::invalid_argument("Scheduler: client '" + name + "' needs a positive period");
  if (phase_ns < now_ns_) throw std::invalid_argument("Scheduler: client '" + name + "' starts in the past");
  clients_.push_back({std::move(name), period_ns, phase_ns, 0, false, std::move(callback)});
}

void Scheduler::add_once(std::string name, drivers::TimeNs at_ns, Callback callback) {
  if (at_ns < now_ns_) throw std::invalid_argument("Scheduler: event '" + name + "' is in the past");
  clients_.push_back({std::move(name), 0, at_ns, 0, false, std::move(callback)});
}

void Scheduler::run_until(drivers::TimeNs end_ns) {
  while (true) {
    Client* next = nullptr;
    for (auto& c : clients_) {
      if (!c.done && (next == nullptr || c.next_ns() < next->next_ns())) next = &c;
    }
    if (next == nullptr || next->next_ns() > end_ns) break;
    now_ns_ = next->next_ns();
    const Tick tick{now_ns_, next->next_index};
    ++next->next_index;
    if (next->period_ns == 0) next->done = true;
    if (observer_) {
      // By value: a callback may add clients, and the name must outlive it.
      const std::string name = next->name;
      observer_(name, true);
      next->callback(tick);
      observer_(name, false);
    } else {
      next->callback(tick);
    }
  }
  now_ns_ = std::max(now_ns_, end_ns);
}

}  // namespace sim
