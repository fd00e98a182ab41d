#include "robot/stack_program.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "config/load_error.h"
#include "config/yaml_node.h"
#include "rosio/ros_error.h"
#include "rosio/stack_link.h"
#include "stack/reactive_stack.h"
#include "stack/stack_report.h"
#include "stack/viewpoint_stack.h"

namespace robot {
namespace {

// Either stack behind one face: the loop below does not care which.
class AnyStack {
 public:
  virtual ~AnyStack() = default;
  virtual void set_desired(const drivers::VelocityCommand& desired) = 0;
  virtual void tick(drivers::TimeNs now) = 0;
  virtual drivers::TimeNs next_deadline_ns() const = 0;
  virtual drivers::StackReport report(drivers::TimeNs now) const = 0;
};

class Reactive : public AnyStack {
 public:
  Reactive(const stack::ReactiveStackConfig& c, rosio::StackLink* link) : s_(c, &link->laser(), &link->base()) {}
  void set_desired(const drivers::VelocityCommand& d) override { s_.set_desired(d); }
  void tick(drivers::TimeNs now) override { s_.tick(now); }
  drivers::TimeNs next_deadline_ns() const override { return s_.next_deadline_ns(); }
  drivers::StackReport report(drivers::TimeNs now) const override { return stack::report_of(s_, now); }

 private:
  stack::ReactiveStack s_;
};

class Viewpoint : public AnyStack {
 public:
  Viewpoint(const stack::ViewpointStackConfig& c, rosio::StackLink* link) : s_(c, &link->laser(), &link->stereo(), &link->base()) {}
  void set_desired(const drivers::VelocityCommand&) override {}  // the planner makes its own commands
  void tick(drivers::TimeNs now) override { s_.tick(now); }
  drivers::TimeNs next_deadline_ns() const override { return s_.next_deadline_ns(); }
  drivers::StackReport report(drivers::TimeNs now) const override { return stack::report_of(s_, now); }

 private:
  stack::ViewpointStack s_;
};

struct StackChoice {
  std::optional<stack::ReactiveStackConfig> reactive;
  std::optional<stack::ViewpointStackConfig> viewpoint;
};

StackChoice load_stack(const StackProgramOptions& o) {
  const config::YamlNode node = load_stack_section(o.stack, o.set);
  StackChoice c;
  if (const auto r = node.optional("reactive")) c.reactive = stack::load_reactive_stack_config(*r);
  else c.viewpoint = stack::load_viewpoint_stack_config(node["viewpoint"]);
  return c;
}

std::unique_ptr<rosio::StackLink> make_link(const StackProgramOptions& o, const StackChoice& c) {
  const rosio::StackLink::Needs needs{c.viewpoint.has_value(), c.reactive.has_value()};
  if (o.drivers.empty()) return rosio::make_ros_link(rosio::RosConfig{}, needs);
  const config::YamlNode d = config::YamlNode::load_file(o.drivers);
  d.allow_only({"ros", "replay"});
  if (d.keys().size() != 1) d.fail("exactly one kind of drivers: ros (topics) or replay (a bag); sim drivers are `nodsim run`");
  if (const auto r = d.optional("ros")) return rosio::make_ros_link(rosio::load_ros_config(*r), needs);
  const config::YamlNode r = d["replay"];
  r.allow_only({"bag", "record", "ros"});
  const rosio::RosConfig ros = r.has("ros") ? rosio::load_ros_config(r["ros"]) : rosio::RosConfig{};
  return rosio::make_replay_link(r["bag"].file_path().string(), ros, r.has("record") ? r["record"].file_path().string() : "");
}

int run(const StackProgramOptions& o) {
  const StackChoice choice = load_stack(o);
  std::unique_ptr<rosio::StackLink> link = make_link(o, choice);
  std::unique_ptr<AnyStack> s;
  std::int64_t instants = 0;
  while (auto instant = link->next()) {
    if (!s) {
      // Made at the first instant: the viewpoint stack's goal comes with it.
      if (choice.reactive) s = std::make_unique<Reactive>(*choice.reactive, link.get());
      else {
        stack::ViewpointStackConfig c = *choice.viewpoint;
        if (instant->goal) c.goal = instant->goal;
        s = std::make_unique<Viewpoint>(c, link.get());
      }
    }
    for (const auto& d : instant->desired) s->set_desired(d);
    s->tick(instant->now_ns);
    link->done(instant->now_ns, s->next_deadline_ns(), s->report(instant->now_ns));
    ++instants;
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(link->command_hash()));
  std::cout << "nodsim-stack: run ended after " << instants << " instants, " << link->commands() << " velocity commands, command_hash "
            << hash << "\n";
  return 0;
}

}  // namespace

config::YamlNode load_stack_section(const std::string& file, const std::vector<std::string>& set) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  for (const auto& s : set) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw config::LoadError("--set " + s, 0, "", "expected PATH=VALUE");
    const std::string path = s.substr(0, eq);
    root.set_path(path, config::YamlNode::from_text(s.substr(eq + 1), "--set " + s, path), "--set " + s);
  }
  // A scenario carries its stack in `stack:`; the rest of it is the simulator's.
  const config::YamlNode node = root.has("stack") ? root["stack"] : root;
  node.allow_only({"reactive", "viewpoint"});
  if (node.keys().size() != 1) node.fail("exactly one stack: reactive or viewpoint");
  return node;
}

int run_stack_program(const StackProgramOptions& options) {
  try {
    return run(options);
  } catch (const config::LoadError& e) {
    std::cerr << "nodsim-stack: error: " << e.what() << "\n";
    return 2;
  } catch (const rosio::RosError& e) {
    std::cerr << "nodsim-stack: error: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "nodsim-stack: internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace robot
