#include "stack_attachment.h"

namespace apps {

sim::AttachStack attach_stack(const config::YamlNode& node, std::unique_ptr<stack::ReactiveStack>* holder) {
  node.allow_only({"reactive"});
  const stack::ReactiveStackConfig config = stack::load_reactive_stack_config(node["reactive"]);
  return [config, holder](sim::Scheduler* scheduler, sim::SimSensors* sensors, const sim::World& world) {
    *holder = std::make_unique<stack::ReactiveStack>(config, &sensors->laser(), &sensors->base());
    stack::ReactiveStack* s = holder->get();
    scheduler->add_periodic("stack", world.step_ns(), world.time_ns(), [s](const sim::Tick& t) { s->tick(t.now_ns); });
    return [s](const drivers::VelocityCommand& c) { s->set_desired(c); };
  };
}

}  // namespace apps
