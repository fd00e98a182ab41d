#include "apps/snapshot_hooks.h"

#include <memory>

#include "config/load_error.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "apps/framing.h"
#include "apps/scenario_cameras.h"
#include "apps/stack_overlays.h"

namespace apps {

sim::SnapshotHooks make_snapshot_hooks(const std::filesystem::path& out_dir, const sim::Scenario& scenario,
                                       const sim::World& world, const std::vector<sim::TrajectorySample>* trajectory,
                                       const AttachedStack* stack, std::shared_ptr<RendererPool> renderers) {
  // Shared by both hooks, one per image size, made when the first picture
  // of that size is asked for: a run without pictures never makes an
  // OSMesa context.
  if (!renderers) renderers = std::make_shared<RendererPool>();
  const auto get = [renderers, &scenario](const std::string& camera_name) -> render::Renderer& {
    const auto size = camera_size(camera_name, scenario, kSnapshotWidthPx, kSnapshotHeightPx);
    return renderers->get(size.first, size.second);
  };
  const auto camera = [&scenario, &world](const std::string& name, const render::Bounds& focus) {
    try {
      return camera_for(name, scenario, world, focus);
    } catch (const std::invalid_argument& e) {
      throw config::LoadError(scenario.source.string(), 0, "camera", e.what());
    }
  };
  sim::SnapshotHooks hooks;
  hooks.snapshot = [=, &scenario, &world](const std::string& name, const std::string& camera_name, const sim::AssertionFigure* failed) {
    const render::Bounds focus = run_focus(scenario, world, *trajectory, failed);
    const render::CameraSpec spec = camera(camera_name, focus);
    render::Overlays overlays = stack_overlays(*stack, scenario, world, *trajectory);
    if (failed != nullptr) add_figure_overlays(*failed, world, scenario.start_floor_z_m, &overlays);
    // From straight above, tables would hide the path driven under them.
    overlays.always_on_top = spec.projection == render::Projection::kOrthographic;
    if (overlays.always_on_top) add_scale_bar(spec, scenario.start_floor_z_m, &overlays);
    const std::string file = name + ".png";
    render::write_png(get(camera_name).render(world, spec, overlays), out_dir / file);
    return file;
  };
  hooks.visible_pixels = [=, &scenario, &world](const std::string& camera_name, const std::string& body) {
    return get(camera_name).visible_pixels(world, camera(camera_name, run_focus(scenario, world, *trajectory, nullptr)), body);
  };
  return hooks;
}

}  // namespace apps
