// `nodsim render`: the state of a scenario at a sim time as a PNG, with the
// stack's maps and the driven path as overlays. Apps is where the stack and
// the renderer meet: render takes the overlays as plain data.
#include <cmath>
#include <iostream>

#include "apps/commands.h"
#include "apps/exit_codes.h"
#include "apps/package_roots.h"
#include "apps/stack_attachment.h"
#include "apps/stack_overlays.h"
#include "config/load_error.h"
#include "apps/framing.h"
#include "apps/scenario_cameras.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/runner.h"

namespace fs = std::filesystem;

namespace apps {

int render_command(const RenderOptions& options) {
  const fs::path scenario_file(options.scenario);
  sim::Scenario scenario = sim::load_scenario(scenario_file, make_resolver(options.package_path, scenario_file));
  const double duration_s = drivers::ns_to_seconds(scenario.duration_ns);
  if (!(options.at_s >= 0.0 && options.at_s <= duration_s)) {
    throw config::LoadError(scenario.source.string(), 0, "--at",
                            "a sim time in [0, " + std::to_string(duration_s) +
                                "] s, got " + std::to_string(options.at_s));
  }
  // The run up to --at is the scenario's own run, cut short: the same state
  // `nodsim run` passes through at that time.
  scenario.duration_ns = drivers::seconds_to_ns(options.at_s);
  sim::RunOptions run_options;
  run_options.threads = options.threads;
  AttachedStack stack;
  if (scenario.stack) run_options.attach_stack = attach_stack(scenario, &stack);
  sim::ScenarioRunner runner(scenario, run_options);
  const sim::RunResult& result = runner.run();

  render::CameraSpec camera;
  const render::Bounds focus = run_focus(scenario, runner.world(), result.trajectory, nullptr);
  try {
    camera = camera_for(options.camera, scenario, runner.world(), focus);
  } catch (const std::invalid_argument& e) {
    throw config::LoadError(scenario.source.string(), 0, "--camera", e.what());
  }
  render::Overlays overlays;
  if (!options.no_overlays) overlays = stack_overlays(stack, scenario, runner.world(), result.trajectory);
  // From straight above, tables would hide the path driven under them.
  overlays.always_on_top = camera.projection == render::Projection::kOrthographic;
  // A scenario camera has its own size; the renderer's take --width and --height.
  const auto [width, height] = camera_size(options.camera, scenario, options.width, options.height);
  render::Renderer renderer(width, height);
  const render::Image image = renderer.render(runner.world(), camera, overlays);
  try {
    render::write_png(image, options.out);
  } catch (const std::runtime_error& e) {
    throw config::LoadError(options.out, 0, "--out", e.what());
  }
  std::cout << "nodsim: " << scenario.name << " at " << options.at_s << " s, camera " << camera.name << ", "
            << width << "x" << height << " -> " << options.out << "\n";
  return kPassed;
}

}  // namespace apps
