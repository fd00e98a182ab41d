#include "apps/stack_attachment.h"

#include <algorithm>

#include "drivers/pose2d.h"
#include "nav/reactive_avoidance.h"
#include "rosio/ros_error.h"
#include "stack/stack_report.h"

namespace apps {
namespace {

std::vector<std::string> reactive_words() {
  std::vector<std::string> out;
  for (auto st : {nav::ReactiveState::kDriving, nav::ReactiveState::kTurning, nav::ReactiveState::kBackingOff, nav::ReactiveState::kBlocked}) {
    out.emplace_back(nav::status_word(st));
  }
  return out;
}

std::vector<std::string> viewpoint_words() {
  using State = stack::ViewpointStack::State;
  std::vector<std::string> out;
  for (State st : {State::kSearching, State::kDriving, State::kReached, State::kUnreachable, State::kNothingFound}) {
    out.emplace_back(stack::status_word(st));
  }
  return out;
}

// Reads what a stack reports (drivers::StackReport): the reactive stack's
// virtual obstacle map (paper 1, sec. 4) and behaviour (driving, turning,
// backing_off, blocked); the viewpoint stack's objects in odom, its state
// and its committed target (paper 2, secs. 3.2 and 5). In-process the
// report is made from the stack when asked; over ROS it is the latest the
// stack process published.
class ReportProbe : public sim::StackProbe {
 public:
  // `status` apart from the whole report: the monitor asks for it at every
  // poll, and a report carries the obstacle map's points.
  ReportProbe(bool reactive, std::function<std::string()> status, std::function<drivers::StackReport()> report)
      : reactive_(reactive), status_(std::move(status)), report_(std::move(report)) {}
  bool reports_obstacles() const override { return reactive_; }
  std::vector<Eigen::Vector3d> obstacle_points() const override {
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : report_().obstacles) out.emplace_back(p.x_m, p.y_m, p.z_m);
    return out;
  }
  bool reports_status() const override { return true; }
  std::string status() const override { return status_(); }
  std::vector<std::string> status_words() const override { return reactive_ ? reactive_words() : viewpoint_words(); }
  bool reports_objects() const override { return !reactive_; }
  std::vector<Eigen::Vector3d> detected_objects() const override {
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : report_().objects) out.emplace_back(p.x_m, p.y_m, p.z_m);
    return out;
  }
  bool reports_target() const override { return !reactive_; }
  std::optional<Eigen::Vector3d> committed_target() const override {
    const auto t = report_().target;
    if (!t) return std::nullopt;
    return Eigen::Vector3d(t->x_m, t->y_m, t->z_m);
  }
  std::optional<drivers::Pose2D> target_selected_at() const override { return report_().target_selected_at; }

 private:
  bool reactive_;
  std::function<std::string()> status_;
  std::function<drivers::StackReport()> report_;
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

// The drivers the stack runs on: the simulator's, or those through the wire's conversions.
struct StackDrivers {
  drivers::LaserDriver* laser;
  drivers::StereoDriver* stereo;
  drivers::BaseDriver* base;
};
StackDrivers drivers_for(sim::SimSensors* sensors, const sim::World& world, bool stereo, const StackLinkOptions& link, AttachedStack* holder) {
  StackDrivers d{&sensors->laser(), stereo ? &sensors->stereo() : nullptr, &sensors->base()};
  if (link.mode != StackLinkOptions::Mode::kWire) return d;
  holder->wire = std::make_unique<rosio::WireDrivers>(d.laser, d.stereo, d.base, [&world] { return world.time_ns(); });
  return {holder->wire->laser(), holder->wire->stereo(), holder->wire->base()};
}

// The stack in another process: the simulator's ROS node ticks in its place.
sim::StackAttachment attach_remote(sim::Scheduler* scheduler, sim::SimSensors* sensors, const sim::World& world, bool reactive,
                                   const std::optional<drivers::Pose2D>& goal, const StackLinkOptions& link, AttachedStack* holder) {
  const rosio::SimNode::Drivers d{&sensors->laser(), reactive ? nullptr : &sensors->stereo(), &sensors->base()};
  const auto truth = [&world] { return drivers::from_isometry(world.robot_state().pose); };
  holder->node = std::make_unique<rosio::SimNode>(link.ros, d, rosio::SimNode::Needs{!reactive, reactive}, truth, link.record);
  rosio::SimNode* node = holder->node.get();
  if (goal) node->set_goal(*goal);
  holder->probe = std::make_unique<ReportProbe>(reactive, [node] { return node->report().status; }, [node] { return node->report(); });
  scheduler->add_periodic("stack", world.step_ns(), world.time_ns(), [node, holder](const sim::Tick& t) {
    if (!holder->lost.empty()) return;
    try {
      node->tick(t.now_ns);
    } catch (const std::exception& e) {  // RosError, or a message the stack sent that cannot be read
      holder->lost = e.what();
    }
  });
  sim::StackAttachment a;
  a.desired = [node, reactive](const drivers::VelocityCommand& c) {
    if (reactive) node->set_desired(c);
  };
  a.probe = holder->probe.get();
  a.lost = [holder] { return holder->lost; };
  a.finish = [node](drivers::TimeNs now) { node->finish(now); };
  return a;
}

sim::AttachStack attach_reactive(const stack::ReactiveStackConfig& config, AttachedStack* holder, const StackLinkOptions& link) {
  return [config, holder, link](sim::Scheduler* scheduler, sim::SimSensors* sensors, const sim::World& world) {
    *holder = AttachedStack{};
    if (link.mode == StackLinkOptions::Mode::kRos) return attach_remote(scheduler, sensors, world, true, std::nullopt, link, holder);
    const StackDrivers d = drivers_for(sensors, world, false, link, holder);
    holder->reactive = std::make_unique<stack::ReactiveStack>(config, d.laser, d.base);
    stack::ReactiveStack* s = holder->reactive.get();
    holder->probe = std::make_unique<ReportProbe>(true, [s] { return std::string(s->status()); }, [s] { return stack::report_of(*s, 0); });
    scheduler->add_periodic("stack", world.step_ns(), world.time_ns(), [s](const sim::Tick& t) { s->tick(t.now_ns); });
    const bool wire = link.mode == StackLinkOptions::Mode::kWire;
    return sim::StackAttachment{[s, wire](const drivers::VelocityCommand& c) { s->set_desired(wire ? rosio::WireDrivers::desired(c) : c); },
                                holder->probe.get(), {}, {}};
  };
}

sim::AttachStack attach_viewpoint(stack::ViewpointStackConfig config, AttachedStack* holder, const StackLinkOptions& link) {
  return [config, holder, link](sim::Scheduler* scheduler, sim::SimSensors* sensors, const sim::World& world) mutable {
    *holder = AttachedStack{};
    if (link.mode == StackLinkOptions::Mode::kRos) return attach_remote(scheduler, sensors, world, false, config.goal, link, holder);
    if (link.mode == StackLinkOptions::Mode::kWire && config.goal) config.goal = rosio::WireDrivers::goal(*config.goal);
    const StackDrivers d = drivers_for(sensors, world, true, link, holder);
    holder->viewpoint = std::make_unique<stack::ViewpointStack>(config, d.laser, d.stereo, d.base);
    stack::ViewpointStack* s = holder->viewpoint.get();
    holder->probe = std::make_unique<ReportProbe>(false, [s] { return std::string(stack::status_word(s->state())); },
                                                  [s] { return stack::report_of(*s, 0); });
    scheduler->add_periodic("stack", world.step_ns(), world.time_ns(), [s](const sim::Tick& t) { s->tick(t.now_ns); });
    // The planner makes its own commands: desired motions are not its input.
    return sim::StackAttachment{[](const drivers::VelocityCommand&) {}, holder->probe.get(), {}, {}};
  };
}

sim::AttachStack attach_configured(const sim::Scenario& scenario, AttachedStack* holder, const StackLinkOptions& link) {
  const config::YamlNode& node = *scenario.stack;
  node.allow_only({"reactive", "viewpoint"});
  if (node.keys().size() != 1) node.fail("exactly one stack: reactive or viewpoint");
  if (const auto r = node.optional("reactive")) {
    if (!std::holds_alternative<sim::VelocityTask>(scenario.task)) r->fail("a velocity task: the reactive stack follows a desired motion");
    require_sensors(scenario, *r, false);
    return attach_reactive(stack::load_reactive_stack_config(*r), holder, link);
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
  return attach_viewpoint(config, holder, link);
}

}  // namespace

sim::AttachStack attach_stack(const sim::Scenario& scenario, AttachedStack* holder, const StackLinkOptions& link) {
  try {
    return attach_configured(scenario, holder, link);
  } catch (const config::LoadError& e) {
    sim::rethrow_for_overrides(e, scenario);  // a --set stack.* value names the flag
  }
}

}  // namespace apps
