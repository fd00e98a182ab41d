#include <numbers>

#include "perception/virtual_maps.h"

namespace perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void load_map(const config::YamlNode& n, MapConfig* c) {
  c->aperture_rad = n.number_or("aperture_deg", c->aperture_rad / kDeg, 1.0, 360.0, "deg") * kDeg;
  c->resolution_rad = n.number_or("resolution_deg", c->resolution_rad / kDeg, 0.05, 10.0, "deg") * kDeg;
  c->max_range_m = n.number_or("max_range", c->max_range_m, 0.5, 80.0, "m");
  if (const auto t = n.optional("max_transformations")) c->max_transformations = static_cast<int>(t->integer(1, 1'000'000));
}

}  // namespace

VirtualMapsConfig load_virtual_maps_config(const config::YamlNode& node) {
  node.allow_only({"laser_mount", "floor", "corridor", "expiry", "aperture_deg", "resolution_deg", "max_range",
                   "max_transformations"});
  VirtualMapsConfig c;
  if (const auto m = node.optional("laser_mount")) c.mount.translation = (*m).vector3(-5.0, 5.0, "m");
  if (const auto f = node.optional("floor")) {
    f->allow_only({"height_tolerance", "max_slope_deg", "min_step", "min_baseline", "max_baseline", "below_floor",
                   "drop_max_range", "low_objects", "range_sigma", "low_step_sigmas", "min_low_step", "low_baseline"});
    c.floor.height_tolerance_m = f->number_or("height_tolerance", c.floor.height_tolerance_m, 0.0, 0.5, "m");
    c.floor.max_slope_rad = f->number_or("max_slope_deg", c.floor.max_slope_rad / kDeg, 0.0, 90.0, "deg") * kDeg;
    c.floor.min_step_m = f->number_or("min_step", c.floor.min_step_m, 0.0, 0.5, "m");
    c.floor.min_baseline_m = f->number_or("min_baseline", c.floor.min_baseline_m, 0.0, 1.0, "m");
    c.floor.max_baseline_m = f->number_or("max_baseline", c.floor.max_baseline_m, 0.01, 5.0, "m");
    if (c.floor.max_baseline_m <= c.floor.min_baseline_m) (*f)["max_baseline"].fail("a value above min_baseline");
    c.floor.below_floor_m = f->number_or("below_floor", c.floor.below_floor_m, 0.0, 1.0, "m");
    c.floor.drop_max_range_m = f->number_or("drop_max_range", c.floor.drop_max_range_m, 0.0, 80.0, "m");
    c.floor.low_objects = f->boolean_or("low_objects", c.floor.low_objects);
    c.floor.range_sigma_m = f->number_or("range_sigma", c.floor.range_sigma_m, 0.0, 0.5, "m");
    c.floor.low_step_sigmas = f->number_or("low_step_sigmas", c.floor.low_step_sigmas, 0.0, 1e6, "standard deviations");
    c.floor.min_low_step_m = f->number_or("min_low_step", c.floor.min_low_step_m, 0.0, 0.5, "m");
    c.floor.low_baseline_m = f->number_or("low_baseline", c.floor.low_baseline_m, 0.0, 1.0, "m");
  }
  if (const auto e = node.optional("expiry")) {
    e->allow_only({"occlusion_margin"});
    c.expiry.occlusion_margin_m = e->number_or("occlusion_margin", c.expiry.occlusion_margin_m, 0.0, 1.0, "m");
  }
  if (const auto k = node.optional("corridor")) {
    k->allow_only({"max_height"});
    c.corridor.max_height_m = k->number_or("max_height", c.corridor.max_height_m, 0.0, 5.0, "m");
  }
  load_map(node, &c.obstacle_map);
  c.structure_map = c.obstacle_map;
  return c;
}

}  // namespace perception
