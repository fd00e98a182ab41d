// URDF through urdfdom, with tinyxml (urdfdom's own parser) used first for
// what urdfdom cannot say: the line of a malformed element.
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "sim/articulation.h"
#include "config/load_error.h"
#include "config/text_file.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

constexpr double kMaxSize = 1000.0;   // m
constexpr double kMaxMass = 1.0e5;    // kg

// Collects urdfdom's console messages so they can go into the config::LoadError
// instead of to stderr. Installed only for the duration of one parse.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() { console_bridge::useOutputHandler(this); }
  ~CapturedConsole() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

struct ElementLines {
  std::map<std::string, int> links;
  std::map<std::string, int> joints;
  // Per link, the line of each <visual> and <collision>: urdfdom drops an
  // element it cannot parse with only a log line, so the counts are compared.
  std::map<std::string, std::vector<int>> visuals;
  std::map<std::string, std::vector<int>> collisions;
};

// Parses the XML, checks the structure urdfdom would only log about, and
// records where each link and joint is.
ElementLines check_xml(const std::string& text, const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    throw config::LoadError(file, doc.ErrorRow(), "", std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw config::LoadError(file, robot ? robot->Row() : 0, "", "expected a <robot> root element");
  }
  if (robot->Attribute("name") == nullptr) throw config::LoadError(file, robot->Row(), "robot", "missing attribute 'name'");
  ElementLines lines;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) throw config::LoadError(file, e->Row(), "link", "missing attribute 'name'");
    if (!lines.links.emplace(name, e->Row()).second) {
      throw config::LoadError(file, e->Row(), std::string("link '") + name + "'", "duplicate link name");
    }
    for (const TiXmlElement* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
      lines.visuals[name].push_back(v->Row());
    }
    for (const TiXmlElement* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
      lines.collisions[name].push_back(c->Row());
    }
  }
  if (lines.links.empty()) throw config::LoadError(file, robot->Row(), "robot", "expected at least one <link>");
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) throw config::LoadError(file, e->Row(), "joint", "missing attribute 'name'");
    const std::string field = std::string("joint '") + name + "'";
    if (!lines.joints.emplace(name, e->Row()).second) throw config::LoadError(file, e->Row(), field, "duplicate joint name");
    for (const char* role : {"parent", "child"}) {
      const TiXmlElement* ref = e->FirstChildElement(role);
      const char* link = ref ? ref->Attribute("link") : nullptr;
      if (link == nullptr) {
        throw config::LoadError(file, e->Row(), field, std::string("missing <") + role + " link=\"...\"/>");
      }
      if (!lines.links.count(link)) {
        throw config::LoadError(file, ref->Row(), field,
                        std::string(role) + " link '" + link + "' does not exist (expected the name of a <link>)");
      }
    }
  }
  return lines;
}

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return out;
}

class Converter {
 public:
  Converter(std::string file, const PackageResolver& resolver, const ElementLines& lines, std::string messages)
      : file_(std::move(file)), resolver_(resolver), lines_(lines), messages_(std::move(messages)) {}

  std::shared_ptr<const Articulation> convert(const urdf::ModelInterface& model) {
    auto out = std::make_shared<Articulation>();
    out->name = model.getName();
    out->source = file_;
    const auto root = model.getRoot();
    if (!root) throw config::LoadError(file_, 0, "robot", "no root link (expected a tree of links)");
    // Breadth-first from the root, so links[0] is the root and parents come first.
    std::deque<urdf::LinkConstSharedPtr> queue{root};
    std::map<std::string, int> index;
    while (!queue.empty()) {
      const auto link = queue.front();
      queue.pop_front();
      index[link->name] = static_cast<int>(out->links.size());
      out->links.push_back(convert_link(*link));
      for (const auto& child_joint : link->child_joints) {
        out->joints.push_back(convert_joint(*child_joint));
        queue.push_back(model.getLink(child_joint->child_link_name));
      }
    }
    if (out->links.size() != model.links_.size()) {
      throw config::LoadError(file_, 0, "robot", "links not connected to the root '" + root->name + "' (expected one tree)");
    }
    for (auto& j : out->joints) {
      j.parent = index.at(parent_names_[j.name]);
      j.child = index.at(child_names_[j.name]);
    }
    out->meshes_loaded = meshes_.size();
    return out;
  }

 private:
  config::SourceRef at_link(const std::string& link, const std::string& what) const {
    return {file_, line_of(lines_.links, link), "link '" + link + "' " + what};
  }
  static int line_of(const std::map<std::string, int>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? 0 : it->second;
  }

  static void check(bool ok, const config::SourceRef& where, const std::string& expected) {
    if (!ok) throw config::LoadError(where, "expected " + expected);
  }
  static bool size_ok(double v) { return std::isfinite(v) && v > 0.0 && v <= kMaxSize; }

  void check_pose(const urdf::Pose& p, const config::SourceRef& where) const {
    const double values[] = {p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
    for (double v : values) check(std::isfinite(v) && std::fabs(v) <= 1e4, where, "a finite origin within 10 km");
  }

  Geometry convert_geometry(const urdf::Geometry* g, const config::SourceRef& where) {
    check(g != nullptr, where, "a <geometry> element");
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box*>(g)->dim;
        check(size_ok(d.x) && size_ok(d.y) && size_ok(d.z), where, "box size of three positive finite numbers up to 1000 m");
        return Box{{d.x, d.y, d.z}};
      }
      case urdf::Geometry::CYLINDER: {
        const auto* c = static_cast<const urdf::Cylinder*>(g);
        check(size_ok(c->radius) && size_ok(c->length), where, "cylinder radius and length positive finite up to 1000 m");
        return Cylinder{c->radius, c->length};
      }
      case urdf::Geometry::SPHERE: {
        const auto* s = static_cast<const urdf::Sphere*>(g);
        check(size_ok(s->radius), where, "sphere radius positive finite up to 1000 m");
        return Sphere{s->radius};
      }
      case urdf::Geometry::MESH: {
        const auto* m = static_cast<const urdf::Mesh*>(g);
        const Eigen::Vector3d scale(m->scale.x, m->scale.y, m->scale.z);
        check(scale.allFinite() && scale.minCoeff() > 0.0 && scale.maxCoeff() <= kMaxSize, where, "a positive finite mesh scale");
        const fs::path path = resolver_.resolve(m->filename, where);
        auto& cached = meshes_[path.string()];
        if (!cached) cached = resolver_.load_mesh(path, where);
        return Mesh{cached, scale};
      }
    }
    throw config::LoadError(where, "expected box, cylinder, sphere or mesh geometry");
  }

  // Fails when urdfdom parsed fewer elements than the XML holds.
  void check_count(const std::map<std::string, std::vector<int>>& elements, const std::string& link, std::size_t parsed,
                   const std::string& kind) const {
    const auto it = elements.find(link);
    const std::size_t written = it == elements.end() ? 0 : it->second.size();
    if (parsed == written) return;
    const int line = parsed < written ? it->second[parsed] : line_of(lines_.links, link);
    throw config::LoadError(file_, line, "link '" + link + "' " + kind + " " + std::to_string(parsed),
                    "urdfdom could not parse this element (" + (messages_.empty() ? "no reason given" : messages_) +
                        "); expected valid geometry with finite, positive sizes");
  }

  Link convert_link(const urdf::Link& link) {
    check_count(lines_.visuals, link.name, link.visual_array.size(), "visual");
    check_count(lines_.collisions, link.name, link.collision_array.size(), "collision");
    Link out;
    out.name = link.name;
    out.line = line_of(lines_.links, link.name);
    if (link.inertial) {
      const auto& in = *link.inertial;
      const config::SourceRef where = at_link(link.name, "inertial");
      check(std::isfinite(in.mass) && in.mass >= 0.0 && in.mass <= kMaxMass, where, "mass in [0, 100000] kg");
      check_pose(in.origin, where);
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      check(inertia.allFinite() && in.ixx >= 0 && in.iyy >= 0 && in.izz >= 0 && inertia.cwiseAbs().maxCoeff() <= kMaxMass * 1e3,
            where, "a finite inertia with non-negative diagonal (kg m^2)");
      const Eigen::Isometry3d origin = to_eigen(in.origin);
      out.inertial.mass_kg = in.mass;
      out.inertial.com = origin.translation();
      out.inertial.inertia = origin.linear() * inertia * origin.linear().transpose();
    }
    std::string link_material;
    for (std::size_t i = 0; i < link.visual_array.size(); ++i) {
      const auto& v = *link.visual_array[i];
      const config::SourceRef where = at_link(link.name, "visual " + std::to_string(i));
      check_pose(v.origin, where);
      Visual visual;
      visual.pose = to_eigen(v.origin);
      visual.geometry = convert_geometry(v.geometry.get(), where);
      if (v.material) {
        visual.material = v.material->name;
        const auto& c = v.material->color;
        visual.rgba = {c.r, c.g, c.b, c.a};
        for (double x : visual.rgba) check(std::isfinite(x) && x >= 0.0 && x <= 1.0, where, "colour components in [0, 1]");
        if (link_material.empty()) link_material = visual.material;
      }
      out.visuals.push_back(std::move(visual));
    }
    for (std::size_t i = 0; i < link.collision_array.size(); ++i) {
      const auto& c = *link.collision_array[i];
      const config::SourceRef where = at_link(link.name, "collision " + std::to_string(i));
      check_pose(c.origin, where);
      out.collisions.push_back(Shape{to_eigen(c.origin), convert_geometry(c.geometry.get(), where), link_material});
    }
    return out;
  }

  Joint convert_joint(const urdf::Joint& joint) {
    Joint out;
    out.name = joint.name;
    out.line = line_of(lines_.joints, joint.name);
    const config::SourceRef where{file_, out.line, "joint '" + joint.name + "'"};
    switch (joint.type) {
      case urdf::Joint::FIXED: out.type = JointType::kFixed; break;
      case urdf::Joint::REVOLUTE: out.type = JointType::kRevolute; break;
      case urdf::Joint::CONTINUOUS: out.type = JointType::kContinuous; break;
      case urdf::Joint::PRISMATIC: out.type = JointType::kPrismatic; break;
      default:
        throw config::LoadError(where, "unsupported joint type (expected fixed, revolute, continuous or prismatic)");
    }
    check_pose(joint.parent_to_joint_origin_transform, where);
    out.origin = to_eigen(joint.parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    if (out.type != JointType::kFixed) {
      check(out.axis.allFinite() && out.axis.norm() > 1e-9, where, "a non-zero finite axis");
      out.axis.normalize();
    }
    if (joint.limits) {
      out.lower = joint.limits->lower;
      out.upper = joint.limits->upper;
      out.effort = joint.limits->effort;
      out.velocity = joint.limits->velocity;
      check(std::isfinite(out.lower) && std::isfinite(out.upper) && std::isfinite(out.effort) &&
                std::isfinite(out.velocity) && out.effort >= 0 && out.velocity >= 0,
            where, "finite limits with non-negative effort and velocity");
    }
    if (out.type == JointType::kRevolute || out.type == JointType::kPrismatic) {
      check(out.lower <= out.upper, where, "limit lower <= upper");
    }
    parent_names_[joint.name] = joint.parent_link_name;
    child_names_[joint.name] = joint.child_link_name;
    return out;
  }

  std::string file_;
  const PackageResolver& resolver_;
  const ElementLines& lines_;
  std::string messages_;  // what urdfdom logged while parsing
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
  std::map<std::string, std::string> parent_names_;
  std::map<std::string, std::string> child_names_;
};

}  // namespace

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

int Articulation::link_index(const std::string& link) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link) return static_cast<int>(i);
  }
  return -1;
}

int Articulation::joint_index(const std::string& joint) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Isometry3d joint_motion(const Joint& joint, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::kPrismatic) m.translation() = q * joint.axis;
  if (joint.type == JointType::kRevolute || joint.type == JointType::kContinuous) {
    m.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  }
  return m;
}

std::vector<Eigen::Isometry3d> Articulation::link_poses(const std::vector<double>& q) const {
  std::vector<Eigen::Isometry3d> poses(links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    const double position = j < q.size() ? q[j] : 0.0;
    poses[static_cast<std::size_t>(joint.child)] =
        poses[static_cast<std::size_t>(joint.parent)] * joint.origin * joint_motion(joint, position);
  }
  return poses;
}

std::shared_ptr<const Articulation> load_urdf(const fs::path& file, const PackageResolver& resolver) {
  const std::string name = file.string();
  const std::string text = config::read_text_file(file, "URDF XML");
  const ElementLines lines = check_xml(text, name);
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    CapturedConsole console;
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      console.messages += (console.messages.empty() ? "" : "; ") + std::string(e.what());
    }
    messages = console.messages;
  }
  if (!model) throw config::LoadError(name, 0, "", "urdfdom rejected the model: " + (messages.empty() ? "no reason given" : messages));
  return Converter(name, resolver, lines, messages).convert(*model);
}

}  // namespace sim
