// `nodsim render`: the state of a scenario at a sim time as a PNG, with the
// stack's maps and the driven path as overlays. Apps is where the stack and
// the renderer meet: render takes the overlays as plain data.
#include <cmath>
#include <iostream>

#include "commands.h"
#include "exit_codes.h"
#include "package_roots.h"
#include "stack_attachment.h"
#include "config/load_error.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/runner.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

// The reactive stack's last scan and virtual maps, in the world. They are in
// base_link at the last scan; the true pose now is that within one scan period.
void add_stack_overlays(const stack::ReactiveStack& s, const sim::World& world, render::Overlays* out) {
  const Eigen::Isometry3d base = world.robot_state().pose;
  const perception::VirtualMaps& maps = s.maps();
  const double corridor_top = maps.config().corridor.max_height_m;
  const auto& points = maps.last_points();
  const auto& classes = maps.last_classes();
  for (std::size_t i = 0; i < points.size() && i < classes.size(); ++i) {
    if (classes[i] == perception::PointClass::kMaxRange) continue;
    render::PointClass c = render::PointClass::kObstacle;
    if (classes[i] == perception::PointClass::kFloor) c = render::PointClass::kFloor;
    if (classes[i] == perception::PointClass::kObstacle && points[i].p.z() > corridor_top) c = render::PointClass::kStructure;
    out->laser_points.push_back({base * points[i].p, c});
  }
  const auto map_points = [&base](const perception::VirtualMap& map, const render::Rgba& colour) {
    render::PointSet set;
    set.colour = colour;
    set.size_px = 4.0f;
    for (int b = 0; b < map.size(); ++b) {
      const perception::MapPoint& p = map.at(b);
      if (!p.dummy) set.points.push_back(base * Eigen::Vector3d(p.x_m, p.y_m, p.z_m));
    }
    return set;
  };
  out->point_sets.push_back(map_points(maps.obstacles(), {1.0f, 0.55f, 0.0f, 1.0f}));
  out->point_sets.push_back(map_points(maps.structure(), {0.55f, 0.35f, 1.0f, 1.0f}));
}

}  // namespace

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
  std::unique_ptr<stack::ReactiveStack> stack;
  if (scenario.stack) run_options.attach_stack = attach_stack(*scenario.stack, &stack);
  sim::ScenarioRunner runner(scenario, run_options);
  const sim::RunResult& result = runner.run();

  render::CameraSpec camera;
  try {
    camera = render::resolve_camera(options.camera, runner.world(), scenario.sensors.stereo);
  } catch (const std::invalid_argument& e) {
    throw config::LoadError(scenario.source.string(), 0, "--camera", e.what());
  }
  render::Overlays overlays;
  // From straight above, tables would hide the path driven under them.
  overlays.always_on_top = camera.projection == render::Projection::kOrthographic;
  if (!options.no_overlays) {
    overlays.polylines.push_back(render::driven_path(result.trajectory));
    if (stack) add_stack_overlays(*stack, runner.world(), &overlays);
  }
  render::Renderer renderer(options.width, options.height);
  const render::Image image = renderer.render(runner.world(), camera, overlays);
  try {
    render::write_png(image, options.out);
  } catch (const std::runtime_error& e) {
    throw config::LoadError(options.out, 0, "--out", e.what());
  }
  std::cout << "nodsim: " << scenario.name << " at " << options.at_s << " s, camera " << camera.name << ", "
            << options.width << "x" << options.height << " -> " << options.out << "\n";
  return kPassed;
}

}  // namespace apps
