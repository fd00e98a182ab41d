#include "testing/closed_loop.h"

#include <stdexcept>

#include "testing/sensor_scenes.h"

namespace sim::test {

ClosedLoop::ClosedLoop(WorldModel model, const ClosedLoopOptions& options)
    : model_(std::move(model)), robot_(pioneer()), floors_(options.floors) {
  world_ = std::make_unique<World>(model_, &robot_, options.start);
  scheduler_.add_periodic("physics", world_->step_ns(), world_->step_ns(), [this](const Tick&) { step_physics(); });
  sensors_ = std::make_unique<SimSensors>(world_.get(), options.sensors, options.seed, options.threads);
  sensors_->register_clients(&scheduler_, world_->step_ns());
}

ClosedLoop::ClosedLoop(WorldModel model) : ClosedLoop(std::move(model), ClosedLoopOptions()) {}

void ClosedLoop::step_physics() {
  world_->step();
  for (const auto& b : world_->robot_contacts()) {
    if (!floors_.count(b)) touched_.insert(b);
  }
  for (const auto& observe : observers_) observe(*world_);
}

void ClosedLoop::add_stack(StackTick tick, std::optional<drivers::TimeNs> first_tick_ns) {
  if (has_stack_) throw std::logic_error("ClosedLoop: a second stack; the loop runs one, ticked after the sensors");
  has_stack_ = true;
  scheduler_.add_periodic("stack", world_->step_ns(), first_tick_ns.value_or(world_->time_ns()),
                          [tick = std::move(tick)](const Tick& t) { tick(t.now_ns); });
}

void ClosedLoop::on_step(StepObserver observer) { observers_.push_back(std::move(observer)); }

void ClosedLoop::run_for(double seconds) { run_for_ns(drivers::seconds_to_ns(seconds)); }

void ClosedLoop::run_for_ns(drivers::TimeNs duration_ns) { scheduler_.run_until(scheduler_.now_ns() + duration_ns); }

}  // namespace sim::test
