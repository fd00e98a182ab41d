#include "apps/snapshot_hooks.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "config/load_error.h"
#include "render/camera.h"
#include "render/golden.h"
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
  // Goldens are rewritten only on request, and then every such assertion
  // passes saying so: look at the new PNGs before committing them.
  const char* update = std::getenv("NODSIM_UPDATE_GOLDENS");
  const bool update_goldens = update != nullptr && std::string(update) == "1";
  hooks.match_golden = [=, &scenario, &world](const std::string& name, const sim::MatchesGolden& check) {
    const render::CameraSpec spec = camera(check.camera, run_focus(scenario, world, *trajectory, nullptr));
    render::Overlays overlays = stack_overlays(*stack, scenario, world, *trajectory);
    overlays.always_on_top = spec.projection == render::Projection::kOrthographic;
    if (overlays.always_on_top) add_scale_bar(spec, scenario.start_floor_z_m, &overlays);
    const render::Image image = get(check.camera).render(world, spec, overlays);
    sim::SnapshotHooks::GoldenOutcome out;
    out.snapshot = name + ".png";
    render::write_png(image, out_dir / out.snapshot);
    if (update_goldens) {
      std::filesystem::create_directories(std::filesystem::path(check.golden).parent_path());
      render::write_png(image, check.golden);
      out.passed = true;
      out.message = "golden written: " + check.golden + " (NODSIM_UPDATE_GOLDENS=1)";
      return out;
    }
    const std::string diff = name + "_diff.png";
    const render::GoldenResult r = render::compare_to_golden(image, check.golden, check.tolerance, check.max_fraction, out_dir / diff);
    out.passed = r.passed;
    char what[200];
    std::snprintf(what, sizeof what, "camera '%s' matched %s: %ld pixels (%.3f%%) off by more than %d (at most %.3f%% allowed)",
                  check.camera.c_str(), std::filesystem::path(check.golden).filename().c_str(), r.differing_pixels,
                  100.0 * r.differing_fraction, check.tolerance, 100.0 * check.max_fraction);
    out.message = r.passed ? std::string(what) : r.message;
    return out;
  };
  hooks.visible_pixels = [=, &scenario, &world](const std::string& camera_name, const std::string& body) {
    return get(camera_name).visible_pixels(world, camera(camera_name, run_focus(scenario, world, *trajectory, nullptr)), body);
  };
  return hooks;
}

}  // namespace apps
