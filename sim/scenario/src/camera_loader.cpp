#include "camera_loader.h"

#include "assertion_fields.h"

namespace sim {
namespace {

ScenarioCamera load_camera(const config::YamlNode& n, const std::vector<std::string>& bodies) {
  n.allow_only({"name", "position", "look_at", "look_at_body", "hfov_deg", "top", "size"});
  ScenarioCamera c;
  c.name = n["name"].string();
  c.line = n["name"].line();
  if (c.name.empty() || c.name.find_first_of("/\\ .") != std::string::npos) n["name"].fail("a name without '/', '\\', '.' or spaces");
  if (n.has("position") == n.has("top")) n.fail("exactly one of 'position' (a perspective camera) or 'top' (a view straight down)");
  if (n.has("position")) {
    c.position_m = n["position"].vector3(-fields::kMaxCoord, fields::kMaxCoord, "m");
    if (n.has("look_at") == n.has("look_at_body")) n.fail("exactly one of 'look_at' ([x, y, z]) or 'look_at_body' (a body's name)");
    if (n.has("look_at")) {
      c.look_at_m = n["look_at"].vector3(-fields::kMaxCoord, fields::kMaxCoord, "m");
      if ((*c.look_at_m - *c.position_m).norm() < 1e-3) n["look_at"].fail("a point at least 1 mm from 'position'");
    } else {
      c.look_at_body = fields::body_name(n["look_at_body"], bodies);
    }
    c.hfov_deg = n.number_or("hfov_deg", c.hfov_deg, 1.0, 170.0, "deg");
  } else {
    const config::YamlNode top = n["top"];
    if (n.has("hfov_deg")) n["hfov_deg"].fail("no field of view for a top view (it is orthographic)");
    if (n.has("look_at") || n.has("look_at_body")) n.fail("no look_at for a top view (it looks straight down)");
    Eigen::Vector2d min, max;
    fields::box2(top, &min, &max);
    c.top_m = Eigen::AlignedBox2d(min, max);
  }
  if (n.has("size")) {
    const auto size = n["size"].numbers(2, 16, 4096, "pixels");
    if (size[0] != static_cast<int>(size[0]) || size[1] != static_cast<int>(size[1])) n["size"].fail("whole pixels [width, height]");
    c.width_px = static_cast<int>(size[0]);
    c.height_px = static_cast<int>(size[1]);
  }
  return c;
}

}  // namespace

std::vector<ScenarioCamera> load_cameras(const config::YamlNode& root, const std::vector<std::string>& bodies) {
  std::vector<ScenarioCamera> cameras;
  const auto list = root.optional("cameras");
  if (!list) return cameras;
  if (!list->is_sequence()) list->fail("a list of cameras");
  for (std::size_t i = 0; i < list->size(); ++i) {
    cameras.push_back(load_camera(list->at(i), bodies));
    for (std::size_t k = 0; k + 1 < cameras.size(); ++k) {
      if (cameras[k].name == cameras.back().name) list->at(i)["name"].fail("a name no other camera has");
    }
  }
  return cameras;
}

}  // namespace sim
