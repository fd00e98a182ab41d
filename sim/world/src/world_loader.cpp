#include <cmath>
#include <set>

#include "config/load_error.h"
#include "config/yaml_node.h"
#include "sim/world_model.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

constexpr double kMaxSize = 1000.0;  // m
constexpr double kMinSize = 1e-4;    // m; thinner than this is an authoring mistake
constexpr double kMaxMass = 1.0e5;   // kg

Geometry load_geometry(const config::YamlNode& node, const std::string& kind, const PackageResolver& resolver) {
  if (kind == "box") {
    const auto v = node.numbers(3, kMinSize, kMaxSize, "m");
    return Box{{v[0], v[1], v[2]}};
  }
  if (kind == "cylinder") {
    node.allow_only({"radius", "length"});
    return Cylinder{node["radius"].number(kMinSize, kMaxSize, "m"), node["length"].number(kMinSize, kMaxSize, "m")};
  }
  if (kind == "sphere") return Sphere{node.number(kMinSize, kMaxSize, "m")};
  node.allow_only({"uri", "scale"});
  const auto uri = node["uri"];
  const config::SourceRef where{node.file(), uri.line(), uri.path()};
  Mesh mesh;
  mesh.mesh = resolver.load_mesh(resolver.resolve(uri.string(), where), where);
  if (const auto scale = node.optional("scale")) mesh.scale = scale->vector3(1e-6, kMaxSize, "");
  return mesh;
}

std::string material_ref(const config::YamlNode& node, const std::map<std::string, Material>& materials) {
  const auto ref = node.optional("material");
  if (!ref) return "default";
  const std::string name = ref->string();
  if (!materials.count(name)) {
    std::string known;
    for (const auto& [k, _] : materials) known += (known.empty() ? "" : ", ") + k;
    ref->fail("the name of a material defined under 'materials' (" + known + "), got '" + name + "'");
  }
  return name;
}

Shape box_shape(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double yaw, std::string material) {
  Shape s;
  s.geometry = Box{size};
  s.pose.translation() = centre;
  s.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.material = std::move(material);
  return s;
}

BodyModel load_floor(const config::YamlNode& node, const std::map<std::string, Material>& materials) {
  node.allow_only({"size", "center", "z", "thickness", "material"});
  const auto size = node["size"].numbers(2, kMinSize, kMaxSize, "m");
  std::vector<double> centre{0.0, 0.0};
  if (const auto c = node.optional("center")) centre = c->numbers(2, -kMaxSize, kMaxSize, "m");
  const double z = node.number_or("z", 0.0, -100.0, 100.0, "m");
  const double thickness = node.number_or("thickness", 0.1, kMinSize, 10.0, "m");
  BodyModel floor;
  floor.name = "floor";
  floor.shapes.push_back(box_shape({size[0], size[1], thickness}, {centre[0], centre[1], z - thickness / 2}, 0.0,
                                   material_ref(node, materials)));
  return floor;
}

BodyModel load_wall(const config::YamlNode& node, std::size_t index, const std::map<std::string, Material>& materials) {
  node.allow_only({"name", "from", "to", "height", "thickness", "base", "material"});
  const auto a = node["from"].numbers(2, -kMaxSize, kMaxSize, "m");
  const auto b = node["to"].numbers(2, -kMaxSize, kMaxSize, "m");
  const double height = node["height"].number(kMinSize, 100.0, "m");
  const double thickness = node.number_or("thickness", 0.1, kMinSize, 10.0, "m");
  const double base = node.number_or("base", 0.0, -100.0, 100.0, "m");
  const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
  if (length < kMinSize) node["to"].fail("a wall end distinct from 'from' (length > 0.1 mm)");
  BodyModel wall;
  wall.name = node.string_or("name", "wall_" + std::to_string(index));
  wall.shapes.push_back(box_shape({length, thickness, height},
                                  {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, base + height / 2},
                                  std::atan2(b[1] - a[1], b[0] - a[0]), material_ref(node, materials)));
  return wall;
}

BodyModel load_body(const config::YamlNode& node, const PackageResolver& resolver,
                    const std::map<std::string, Material>& materials) {
  node.allow_only({"name", "static", "mass", "pose", "shapes"});
  BodyModel body;
  body.name = node["name"].string();
  body.is_static = node.boolean_or("static", false);
  if (!body.is_static) body.mass_kg = node["mass"].number(1e-4, kMaxMass, "kg");
  else if (node.has("mass")) node["mass"].fail("no mass on a static body (static bodies never move)");
  if (const auto pose = node.optional("pose")) body.pose = pose->pose();
  const auto shapes = node["shapes"];
  if (shapes.size() == 0) shapes.fail("at least one shape");
  for (std::size_t i = 0; i < shapes.size(); ++i) body.shapes.push_back(load_shape(shapes.at(i), resolver, materials));
  return body;
}

ModelInstance load_model(const config::YamlNode& node, const PackageResolver& resolver) {
  node.allow_only({"name", "urdf", "pose", "fixed", "joints"});
  ModelInstance model;
  model.name = node["name"].string();
  const auto uri = node["urdf"];
  model.articulation = load_urdf(resolver.resolve(uri.string(), {node.file(), uri.line(), uri.path()}), resolver);
  if (const auto pose = node.optional("pose")) model.pose = pose->pose();
  model.fixed = node.boolean_or("fixed", true);
  model.initial_positions.assign(model.articulation->joints.size(), 0.0);
  if (const auto joints = node.optional("joints")) {
    for (const auto& name : joints->keys()) {
      const int j = model.articulation->joint_index(name);
      if (j < 0) (*joints)[name].fail("a joint of " + model.articulation->source.string() + ", got '" + name + "'");
      const Joint& joint = model.articulation->joints[static_cast<std::size_t>(j)];
      double lo = -1e4, hi = 1e4;
      if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) lo = joint.lower, hi = joint.upper;
      model.initial_positions[static_cast<std::size_t>(j)] = (*joints)[name].number(lo, hi, "rad or m (joint limits)");
    }
  }
  return model;
}

}  // namespace

void load_materials(const config::YamlNode& node, std::map<std::string, Material>* out) {
  for (const auto& name : node.keys()) {
    const auto m = node[name];
    m.allow_only({"rgba", "reflectivity", "round_metal", "textureless", "friction", "restitution"});
    Material material;
    material.name = name;
    if (const auto rgba = m.optional("rgba")) {
      const auto c = rgba->numbers(4, 0.0, 1.0, "");
      material.rgba = {c[0], c[1], c[2], c[3]};
    }
    material.reflectivity = m.number_or("reflectivity", material.reflectivity, 0.0, 1.0, "");
    material.round_metal = m.boolean_or("round_metal", false);
    material.textureless = m.boolean_or("textureless", false);
    material.friction = m.number_or("friction", material.friction, 0.0, 10.0, "");
    material.restitution = m.number_or("restitution", material.restitution, 0.0, 1.0, "");
    (*out)[name] = material;
  }
}

Shape load_shape(const config::YamlNode& node, const PackageResolver& resolver,
                 const std::map<std::string, Material>& materials) {
  node.allow_only({"box", "cylinder", "sphere", "mesh", "pose", "material"});
  std::string kind;
  for (const char* k : {"box", "cylinder", "sphere", "mesh"}) {
    if (!node.has(k)) continue;
    if (!kind.empty()) node.fail("exactly one of box, cylinder, sphere, mesh; got both " + kind + " and " + k);
    kind = k;
  }
  if (kind.empty()) node.fail("one of box, cylinder, sphere, mesh");
  Shape shape;
  shape.geometry = load_geometry(node[kind], kind, resolver);
  if (const auto pose = node.optional("pose")) shape.pose = pose->pose();
  shape.material = material_ref(node, materials);
  return shape;
}

namespace {

// "bodies.can_1.rest" -> "bodies[4].rest", where bodies[4] is named can_1.
std::string by_index(const config::YamlNode& root, const WorldOverride& o) {
  const std::size_t dot = o.path.find('.');
  if (dot == std::string::npos) return o.path;
  const std::string list = o.path.substr(0, dot);
  if (list != "bodies" && list != "models") return o.path;
  const std::size_t end = o.path.find_first_of(".[", dot + 1);
  const std::string name = o.path.substr(dot + 1, end == std::string::npos ? std::string::npos : end - dot - 1);
  const std::string rest = end == std::string::npos ? "" : o.path.substr(end);
  std::string names;
  if (const auto l = root.optional(list); l && l->is_sequence()) {
    for (std::size_t i = 0; i < l->size(); ++i) {
      const auto n = l->at(i).optional("name");
      if (!n || !n->is_scalar()) continue;
      if (n->string() == name) return list + "[" + std::to_string(i) + "]" + rest;
      names += (names.empty() ? "" : ", ") + n->string();
    }
  }
  throw config::LoadError(o.origin, 0, "world." + list + "." + name,
                          "expected the name of one of the world's " + list + " (" + (names.empty() ? "none" : names) + ") in " +
                              root.file());
}

WorldModel load_world_tree(const config::YamlNode& root, const fs::path& file, const PackageResolver& resolver);

}  // namespace

WorldModel load_world(const fs::path& file, const PackageResolver& resolver, const std::vector<WorldOverride>& overrides) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  std::vector<std::pair<std::string, const WorldOverride*>> written;
  for (const WorldOverride& o : overrides) {
    const std::string path = by_index(root, o);
    written.emplace_back(root.set_path(path, config::YamlNode::from_text(o.value, o.origin, "world." + o.path), o.origin), &o);
  }
  try {
    return load_world_tree(root, file, resolver);
  } catch (const config::LoadError& e) {
    // The last override of a field is the one in force.
    for (auto it = written.rbegin(); it != written.rend(); ++it) {
      if (config::field_within(e.field(), it->first)) {
        throw config::LoadError(it->second->origin, 0, "world." + e.field(), e.message() + " (world " + file.string() + ")");
      }
    }
    throw;
  }
}

namespace {

WorldModel load_world_tree(const config::YamlNode& root, const fs::path& file, const PackageResolver& resolver) {
  root.allow_only({"name", "gravity", "materials", "floor", "walls", "bodies", "models"});
  WorldModel world;
  world.source = file;
  world.name = root["name"].string();
  if (const auto g = root.optional("gravity")) world.gravity = g->vector3(-100.0, 100.0, "m/s^2");
  world.materials["default"] = Material{"default"};
  if (const auto m = root.optional("materials")) load_materials(*m, &world.materials);
  if (const auto floor = root.optional("floor")) world.bodies.push_back(load_floor(*floor, world.materials));
  if (const auto walls = root.optional("walls")) {
    for (std::size_t i = 0; i < walls->size(); ++i) world.bodies.push_back(load_wall(walls->at(i), i, world.materials));
  }
  if (const auto bodies = root.optional("bodies")) {
    for (std::size_t i = 0; i < bodies->size(); ++i) world.bodies.push_back(load_body(bodies->at(i), resolver, world.materials));
  }
  if (const auto models = root.optional("models")) {
    for (std::size_t i = 0; i < models->size(); ++i) world.models.push_back(load_model(models->at(i), resolver));
  }
  if (world.bodies.empty() && world.models.empty()) root.fail("at least one of floor, walls, bodies, models (the world is empty)");
  std::set<std::string> names;
  for (const auto& b : world.bodies) {
    if (!names.insert(b.name).second) throw config::LoadError(file.string(), 0, "bodies", "duplicate body name '" + b.name + "'");
  }
  for (const auto& m : world.models) {
    if (!names.insert(m.name).second) throw config::LoadError(file.string(), 0, "models", "duplicate name '" + m.name + "'");
  }
  return world;
}

}  // namespace

}  // namespace sim
