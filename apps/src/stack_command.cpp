// `nodsim stack`: the stack on drivers chosen by configuration. ROS topics
// and a bag are nodsim-stack's (robot/); the simulator's in-process drivers
// are added here, where the simulator is: the stack file becomes the
// scenario's stack: section and the scenario runs as `nodsim run` runs it.
#include "apps/commands.h"
#include "config/yaml_node.h"
#include "robot/stack_program.h"

namespace apps {

int stack_command(const StackCommandOptions& o) {
  if (o.drivers.empty()) return robot::run_stack_program({o.stack, o.drivers, o.set});
  const config::YamlNode d = config::YamlNode::load_file(o.drivers);
  d.allow_only({"sim", "ros", "replay"});
  if (!d.has("sim")) return robot::run_stack_program({o.stack, o.drivers, o.set});
  if (d.keys().size() != 1) d.fail("exactly one kind of drivers: sim, ros or replay");
  const config::YamlNode sim = d["sim"];
  sim.allow_only({"scenario", "out", "seed", "threads"});
  RunOptions run;
  run.scenario = sim["scenario"].file_path().string();
  run.out_dir = sim["out"].string();
  if (const auto s = sim.optional("seed")) run.seed = static_cast<std::uint64_t>(s->integer(0, std::int64_t{1} << 62));
  if (const auto t = sim.optional("threads")) run.threads = static_cast<int>(t->integer(1, 64));
  // The stack file's stack, with its overrides, as the scenario's stack: section.
  run.set.push_back("stack=" + robot::load_stack_section(o.stack, o.set).flow_text());
  return run_command(run);
}

}  // namespace apps
