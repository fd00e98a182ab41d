#include "apps/renderer_pool.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "render/camera.h"
#include "render/overlays.h"
#include "sim/world.h"

namespace apps {

render::Renderer& RendererPool::get(int width, int height) {
  auto& r = renderers_[{width, height}];
  if (!r) r = std::make_unique<render::Renderer>(width, height);
  return *r;
}

namespace {

// Set only when not set so: the sweep warms its renderers while another
// thread validates, and setenv must not race that thread's getenv.
void set_env_once(const char* name, const char* value) {
  const char* now = std::getenv(name);
  if (now == nullptr || std::strcmp(now, value) != 0) setenv(name, value, 1);
}

}  // namespace

void draw_on_calling_thread() {
  // On the calling thread llvmpipe draws the same pixels (each tile is
  // rasterized alike whichever thread takes it); in a forked child its
  // rasterizer threads would not exist, and it would wait for them forever.
  set_env_once("LP_NUM_THREADS", "0");
}

void set_single_threaded_rendering() {
  draw_on_calling_thread();
  set_env_once("MESA_SHADER_CACHE_DISABLE", "true");
}

void warm_up_for_forks(RendererPool* pool, const sim::Scenario& scenario) {
  set_single_threaded_rendering();
  warm_up(pool, scenario);
}

void warm_up(RendererPool* pool, const sim::Scenario& scenario) {
  render::Renderer& r = pool->get(kSnapshotWidthPx, kSnapshotHeightPx);
  const sim::World world(*scenario.world, scenario.robot.get(), sim::RobotPlacement{scenario.start, scenario.start_floor_z_m},
                         sim::WorldOptions{scenario.step_ns});
  render::Overlays o;
  o.laser_points.push_back({Eigen::Vector3d(1, 0, 0), render::PointClass::kObstacle});
  o.point_sets.push_back({{Eigen::Vector3d(1, 1, 0)}, {1, 0, 0, 1}, 4.0f});
  render::Grid2D grid;
  grid.width = grid.height = 2;
  grid.cost = {0.0f, 0.5f, 1.0f, NAN};
  o.grids.push_back(grid);
  o.polylines.push_back({{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)}, {1, 1, 0, 1}, 2.0f});
  o.boxes.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), {0, 1, 1, 1}});
  o.goal = render::GoalPose{1.0, 1.0, 0.0};
  // The object-ID pass (a fifth of the warm-up) only for a scenario that
  // judges visibility: the others never draw it, and a worker that does
  // compiles it on its first use, beside the other workers.
  const bool ids = std::any_of(scenario.assertions.begin(), scenario.assertions.end(),
                               [](const sim::Assertion& a) { return a.kind == "visible" || a.kind == "not_visible"; });
  for (const char* name : {"top", "world"}) {
    const render::CameraSpec camera = render::resolve_camera(name, world);
    o.always_on_top = camera.projection == render::Projection::kOrthographic;
    (void)r.render(world, camera, o);
    if (ids && !world.bodies().empty()) (void)r.visible_pixels(world, camera, world.bodies().front().name);
  }
}

}  // namespace apps
