#include "apps/stack_attachment.h"

#include <algorithm>

#include "drivers/pose2d.h"
#include "nav/reactive_avoidance.h"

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
  std::vector<std::string> status_words() const override {
    std::vector<std::string> out;
    for (auto st : {nav::ReactiveState::kDriving, nav::ReactiveState::kTurning, nav::ReactiveState::kBackingOff, nav::ReactiveState::kBlocked}) {
      out.emplace_back(nav::status_word(st));
    }
    return out;
  }

 private:
  const stack::ReactiveStack* stack_;
};

std::string status_word(stack::ViewpointStack::State state) {
  switch (state) {
    case stack::ViewpointStack::State::kSearching: return "searching";
    case stack::ViewpointStack::State::kDriving: return "driving";
    case stack::ViewpointStack::State::kReached: return "reached";
    case stack::ViewpointStack::State::kUnreachable: return "unreachable";
    case stack::ViewpointStack::State::kNothingFound: return "nothing_found";
  }
  return "";
}

// Reads the viewpoint stack's detected objects (paper 2, sec. 3.2), moved
// from base_link at detection time into the odometry frame, its state and
// the target it committed to (sec. 5), already in the odometry frame.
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
  std::string status() const override { return status_word(stack_->state()); }
  std::vector<std::string> status_words() const override {
    using State = stack::ViewpointStack::State;
    std::vector<std::string> out;
    for (State st : {State::kSearching, State::kDriving, State::kReached, State::kUnreachable, State::kNothingFound}) out.push_back(status_word(st));
    return out;
  }
  bool reports_target() const override { return true; }
  std::optional<Eigen::Vector3d> committed_target() const override {
    if (!stack_->target()) return std::nullopt;
    return stack_->target()->centre_odom;
  }
  std::optional<drivers::Pose2D> target_selected_at() const override {
    if (!stack_->target()) return std::nullopt;
    return stack_->target()->selected_at;
  }

 private:
  const stack::ViewpointStack* stack_;
};

// A stack needs the sensors it reads: a robot without one is a bad
// configuration (exit 2, naming the fields), not a failure inside the run.
void require_sensors(const sim::Scenario& scenario, const config::YamlNode& stack_node, bool needs_stereo) {
  const std::string name = stack_node.path();
  const std::string file = scenario.source.filename().string();
  if (!scenario.sensors.laser_enabled) {
    stack_node.fail("a robot with its laser (" + name + " reads the laser scanner), but " + file + " disables it (sensors.laser.enabled: false)");
  }
  if (needs_stereo && !scenario.sensors.stereo_enabled) {
    stack_node.fail("a robot with its stereo pair (" + name + " fuses the laser with the stereo cloud, paper 2 sec. 3), but " + file +
                    " disables it (sensors.stereo.enabled: false)");
  }
}

sim::AttachStack attach_configured(const sim::Scenario& scenario, AttachedStack* holder) {
  const config::YamlNode& node = *scenario.stack;
  node.allow_only({"reactive", "viewpoint"});
  if (node.keys().size() != 1) node.fail("exactly one stack: reactive or viewpoint");
  if (const auto r = node.optional("reactive")) {
    if (!std::holds_alternative<sim::VelocityTask>(scenario.task)) r->fail("a velocity task: the reactive stack follows a desired motion");
    require_sensors(scenario, *r, false);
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
  require_sensors(scenario, v, true);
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

}  // namespace

sim::AttachStack attach_stack(const sim::Scenario& scenario, AttachedStack* holder) {
  try {
    return attach_configured(scenario, holder);
  } catch (const config::LoadError& e) {
    sim::rethrow_for_overrides(e, scenario);  // a --set stack.* value names the flag
  }
}

}  // namespace apps
