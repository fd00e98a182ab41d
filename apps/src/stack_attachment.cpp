#include "apps/stack_attachment.h"

#include "drivers/pose2d.h"

namespace apps {
namespace {

// Reads the reactive stack's virtual obstacle map (paper 1, sec. 4) and the
// behaviours' state (driving, turning, backing_off, blocked).
class ReactiveProbe : public sim::StackProbe {
 public:
  explicit ReactiveProbe(const stack::ReactiveStack* s) : stack_(s) {}
  bool reports_obstacles() const override { return true; }
  std::vector<Eigen::Vector3d> obstacle_points() const override {
    std::vector<Eigen::Vector3d> out;
    const auto& map = stack_->maps().obstacles();
    for (int b = 0; b < map.size(); ++b) {
      const auto& p = map.at(b);
      if (!p.dummy) out.emplace_back(p.x_m, p.y_m, p.z_m);
    }
    return out;
  }
  bool reports_status() const override { return true; }
  std::string status() const override { return std::string(stack_->status()); }

 private:
  const stack::ReactiveStack* stack_;
};

// Reads the viewpoint stack's detected objects (paper 2, sec. 3.2), moved
// from base_link at detection time into the odometry frame.
class ViewpointProbe : public sim::StackProbe {
 public:
  explicit ViewpointProbe(const stack::ViewpointStack* s) : stack_(s) {}
  bool reports_objects() const override { return true; }
  std::vector<Eigen::Vector3d> detected_objects() const override {
    std::vector<Eigen::Vector3d> out;
    const drivers::Pose2D& at = stack_->objects_pose();
    for (const auto& o : stack_->objects()) {
      const Eigen::Vector2d xy = drivers::apply(at, o.centroid.head<2>());
      out.emplace_back(xy.x(), xy.y(), o.centroid.z());
    }
    return out;
  }
  bool reports_status() const override { return true; }
  std::string status() const override { return std::string(stack_->status()); }

 private:
  const stack::ViewpointStack* stack_;
};

}  // namespace

sim::AttachStack attach_stack(const sim::Scenario& scenario, AttachedStack* holder) {
  const config::YamlNode& node = *scenario.stack;
  node.allow_only({"reactive", "viewpoint"});
  if (node.keys().size() != 1) node.fail("exactly one stack: reactive or viewpoint");
  if (const auto r = node.optional("reactive")) {
    if (!std::holds_alternative<sim::VelocityTask>(scenario.task)) r->fail("a velocity task: the reactive stack follows a desired motion");
    const stack::ReactiveStackConfig config = stack::load_reactive_stack_config(*r);
    return [config, holder](sim::Scheduler* scheduler, sim::SimSensors* sensors, const sim::World& world) {
      *holder = AttachedStack{};
      holder->reactive = std::make_unique<stack::ReactiveStack>(config, &sensors->laser(), &sensors->base());
      stack::ReactiveStack* s = holder->reactive.get();
      holder->probe = std::make_unique<ReactiveProbe>(s);
      scheduler->add_periodic("stack", world.step_ns(), world.time_ns(), [s](const sim::Tick& t) { s->tick(t.now_ns); });
      return sim::StackAttachment{[s](const drivers::VelocityCommand& c) { s->set_desired(c); }, holder->probe.get()};
    };
  }
  const auto v = node["viewpoint"];
  stack::ViewpointStackConfig config = stack::load_viewpoint_stack_config(v);
  if (const auto* g = std::get_if<sim::GoalTask>(&scenario.task)) {
    if (config.goal) v["goal"].fail("no goal here: the scenario's task names it");
    // The odometry frame starts at the start pose.
    config.goal = drivers::relative(scenario.start, g->goal);
  } else if (std::holds_alternative<sim::VelocityTask>(scenario.task) && !config.goal) {
    v.fail("a goal or viewpoint task (task: {goal: {...}} or task: {viewpoint: {}})");
  }
  return [config, holder](sim::Scheduler* scheduler, sim::SimSensors* sensors, const sim::World& world) {
    *holder = AttachedStack{};
    holder->viewpoint = std::make_unique<stack::ViewpointStack>(config, &sensors->laser(), &sensors->stereo(), &sensors->base());
    stack::ViewpointStack* s = holder->viewpoint.get();
    holder->probe = std::make_unique<ViewpointProbe>(s);
    scheduler->add_periodic("stack", world.step_ns(), world.time_ns(), [s](const sim::Tick& t) { s->tick(t.now_ns); });
    // The planner makes its own commands: desired motions are not its input.
    return sim::StackAttachment{[](const drivers::VelocityCommand&) {}, holder->probe.get()};
  };
}

}  // namespace apps
