#include "apps/scenario_cameras.h"

#include <algorithm>
#include <stdexcept>

#include "config/load_error.h"

namespace apps {
namespace {

const sim::ScenarioCamera* find(const sim::Scenario& scenario, const std::string& name) {
  for (const auto& c : scenario.cameras) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

render::CameraSpec from_scenario(const sim::ScenarioCamera& c, const sim::World& world) {
  render::CameraSpec spec;
  spec.name = c.name;
  const render::Bounds all = render::visual_bounds(world);
  const double extent = (all.max - all.min).norm() + 1.0;
  if (c.top_m) {
    const Eigen::Vector2d lo = c.top_m->min(), hi = c.top_m->max();
    spec = render::top_view({{lo.x(), lo.y(), all.min.z()}, {hi.x(), hi.y(), all.min.z()}}, all);
    spec.name = c.name;
    return spec;
  }
  const Eigen::Vector3d target = c.look_at_m ? *c.look_at_m : world.body_bounds(c.look_at_body).center();
  if ((target - *c.position_m).norm() < 1e-3) {
    throw std::invalid_argument("camera '" + c.name + "' is at '" + c.look_at_body + "''s centre: nothing to look at");
  }
  spec.pose = render::look_at_pose(*c.position_m, target);
  spec.hfov_deg = c.hfov_deg;
  spec.far_m = std::max(extent, (target - *c.position_m).norm() + extent);
  return spec;
}

}  // namespace

std::vector<std::string> camera_names_of(const sim::Scenario& scenario) {
  std::vector<std::string> names = render::camera_names();
  for (const auto& c : scenario.cameras) names.push_back(c.name);
  return names;
}

render::CameraSpec camera_for(const std::string& name, const sim::Scenario& scenario, const sim::World& world,
                              const render::Bounds& focus) {
  if (const sim::ScenarioCamera* c = find(scenario, name)) return from_scenario(*c, world);
  return render::resolve_camera(name, world, scenario.sensors.stereo, &focus);
}

std::pair<int, int> camera_size(const std::string& name, const sim::Scenario& scenario, int width, int height) {
  if (const sim::ScenarioCamera* c = find(scenario, name)) return {c->width_px, c->height_px};
  return {width, height};
}

void check_cameras(const sim::Scenario& scenario) {
  const auto& builtin = render::camera_names();
  for (std::size_t i = 0; i < scenario.cameras.size(); ++i) {
    const auto& c = scenario.cameras[i];
    if (std::find(builtin.begin(), builtin.end(), c.name) != builtin.end()) {
      throw config::LoadError(scenario.source.string(), c.line, "cameras[" + std::to_string(i) + "].name",
                              "a name none of the renderer's cameras has (" + c.name + " is one)");
    }
  }
  const auto names = camera_names_of(scenario);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  const auto check = [&](const std::string& camera, int line, const std::string& field) {
    if (std::find(names.begin(), names.end(), camera) == names.end()) {
      throw config::LoadError(scenario.source.string(), line, field, "expected a camera (" + known + "), got '" + camera + "'");
    }
  };
  for (std::size_t i = 0; i < scenario.snapshots.size(); ++i) {
    check(scenario.snapshots[i].camera, scenario.snapshots[i].line, "snapshots[" + std::to_string(i) + "].camera");
  }
  for (std::size_t i = 0; i < scenario.assertions.size(); ++i) {
    const sim::Assertion& a = scenario.assertions[i];
    if (const auto* v = std::any_cast<sim::Visible>(&a.check)) check(v->camera, a.line, "assertions[" + std::to_string(i) + "]." + a.kind + ".camera");
    if (const auto* g = std::any_cast<sim::MatchesGolden>(&a.check)) check(g->camera, a.line, "assertions[" + std::to_string(i) + "]." + a.kind + ".camera");
  }
}

}  // namespace apps
