#include "config/yaml_node.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "config/load_error.h"
#include "config/text_file.h"

namespace config {
namespace {

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// A scalar's text, parsed strictly: the whole text must be a finite number.
std::optional<double> parse_finite(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a sequence";
  return "a mapping";
}

std::string range_text(double lo, double hi, std::string_view unit) {
  std::ostringstream out;
  out << "in [" << lo << ", " << hi << "]";
  if (!unit.empty()) out << " " << unit;
  return out.str();
}

}  // namespace

YamlNode YamlNode::load_file(const std::filesystem::path& file) {
  const std::string text = read_text_file(file, "a YAML mapping");
  auto name = std::make_shared<const std::string>(file.string());
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw LoadError(*name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                    "malformed YAML: " + e.msg);
  }
  YamlNode node(root, name, "");
  if (!root.IsMap()) node.fail("a YAML mapping at the top level, got " + describe(root));
  return node;
}

YamlNode YamlNode::from_text(const std::string& text, const std::string& origin, const std::string& path) {
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw LoadError(origin, 0, path, "malformed YAML: " + e.msg);
  }
  YamlNode node(value, std::make_shared<const std::string>(origin), path);
  node.has_lines_ = false;
  return node;
}

YamlNode::YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::make_shared<YAML::Node>(std::move(node))), file_(std::move(file)), path_(std::move(path)) {}

bool YamlNode::is_map() const { return node().IsMap(); }
bool YamlNode::is_sequence() const { return node().IsSequence(); }
bool YamlNode::is_scalar() const { return node().IsScalar(); }

namespace {

// One step of a field path: a key, or an index into a list.
struct PathStep {
  std::string key;  // empty for an index
  std::size_t index = 0;
};

std::vector<PathStep> parse_field_path(const std::string& path, const std::string& origin) {
  const auto bad = [&](const std::string& why) -> LoadError {
    return LoadError(origin, 0, path, "expected a field path such as stack.viewpoint.tracker.trim_fraction or events[0].at (" + why + ")");
  };
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1 || steps.empty()) throw bad("an index needs a list before it and digits in []");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) throw bad("'" + digits + "' is no index");
      steps.push_back({"", static_cast<std::size_t>(std::stoul(digits))});
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[') throw bad("'.' or '[' after ']'");
      if (i < path.size() && path[i] == '.') ++i;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) throw bad("an empty field name");
    steps.push_back({key, 0});
    i = end == std::string::npos ? path.size() : end;
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) throw bad("a name after the last '.'");
    }
  }
  if (steps.empty()) throw bad("an empty path");
  return steps;
}

}  // namespace

std::string YamlNode::set_path(const std::string& path, const YamlNode& value, const std::string& origin) const {
  const std::vector<PathStep> steps = parse_field_path(path, origin);
  YAML::Node cur = *node_;  // handles on the shared tree: reset() moves them, assignment writes through
  std::string walked = path_;
  std::string added;  // the first field added on the way
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PathStep& step = steps[k];
    const bool last = k + 1 == steps.size();
    const std::string here = step.key.empty() ? walked + "[" + std::to_string(step.index) + "]" : join_path(walked, step.key);
    if (step.key.empty()) {
      if (!cur.IsSequence()) throw LoadError(origin, 0, here, "expected '" + walked + "' to be a list, the file has " + describe(cur));
      if (step.index >= cur.size()) {
        throw LoadError(origin, 0, here, "expected an index below " + std::to_string(cur.size()) + ", the length of '" + walked + "'");
      }
      if (last) {
        YAML::Node element = cur[step.index];
        element = value.node();
        return added.empty() ? here : added;
      }
      YAML::Node next = cur[step.index];
      cur.reset(next);
    } else {
      if (!cur.IsMap()) {
        throw LoadError(origin, 0, here,
                        "expected '" + (walked.empty() ? std::string("the file") : walked) + "' to be a mapping, the file has " + describe(cur));
      }
      if (last) {
        cur[step.key] = value.node();
        return added.empty() ? here : added;
      }
      if (!cur[step.key].IsDefined() || cur[step.key].IsNull()) {
        if (steps[k + 1].key.empty()) throw LoadError(origin, 0, here, "a list the file has (an element cannot be added by index)");
        cur[step.key] = YAML::Node(YAML::NodeType::Map);
        if (added.empty()) added = here;
      }
      YAML::Node next = cur[step.key];
      cur.reset(next);
    }
    walked = here;
  }
  return added.empty() ? walked : added;  // not reached: the last step returns
}

int YamlNode::line() const {
  if (!has_lines_ || !node().IsDefined()) return 0;
  const YAML::Mark mark = node().Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::filesystem::path YamlNode::directory() const {
  return std::filesystem::path(*file_).parent_path();
}

std::filesystem::path YamlNode::file_path() const {
  const std::filesystem::path p = string();
  return p.is_absolute() ? p : directory() / p;
}

void YamlNode::fail(const std::string& expected) const {
  throw LoadError(*file_, line(), path_, "expected " + expected);
}

bool YamlNode::has(const std::string& key) const {
  return node().IsMap() && node()[key].IsDefined();
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node().IsMap()) fail("a mapping with field '" + key + "', got " + describe(node()));
  const YAML::Node child = node()[key];
  if (!child.IsDefined()) {
    throw LoadError(*file_, line(), join_path(path_, key), "required field is missing");
  }
  return YamlNode(child, file_, join_path(path_, key));
}

std::optional<YamlNode> YamlNode::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<std::string> YamlNode::keys() const {
  if (!node().IsMap()) fail("a mapping, got " + describe(node()));
  std::vector<std::string> out;
  for (const auto& entry : node()) {
    if (!entry.first.IsScalar()) {
      YamlNode(entry.first, file_, path_).fail("scalar keys in a mapping");
    }
    out.push_back(entry.first.Scalar());
  }
  return out;
}

void YamlNode::allow_only(std::initializer_list<std::string_view> allowed) const {
  for (const auto& entry : node()) {
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (auto a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw LoadError(*file_, YamlNode(entry.first, file_, path_).line(), join_path(path_, key),
                    "unknown field (expected one of: " + list + ")");
  }
}

std::size_t YamlNode::size() const {
  if (!node().IsSequence()) fail("a sequence, got " + describe(node()));
  return node().size();
}

YamlNode YamlNode::at(std::size_t i) const {
  if (!node().IsSequence() || i >= node().size()) fail("a sequence with element " + std::to_string(i));
  return YamlNode(node()[i], file_, path_ + "[" + std::to_string(i) + "]");
}

double YamlNode::number(double lo, double hi, std::string_view unit) const {
  if (!node().IsScalar()) fail("a finite number " + range_text(lo, hi, unit) + ", got " + describe(node()));
  const auto value = parse_finite(node().Scalar());
  if (!value) fail("a finite number " + range_text(lo, hi, unit) + ", got " + describe(node()));
  if (*value < lo || *value > hi) fail("a number " + range_text(lo, hi, unit) + ", got " + node().Scalar());
  return *value;
}

double YamlNode::number_or(const std::string& key, double fallback, double lo, double hi,
                           std::string_view unit) const {
  const auto child = optional(key);
  return child ? child->number(lo, hi, unit) : fallback;
}

std::int64_t YamlNode::integer(std::int64_t lo, std::int64_t hi) const {
  const std::string expected =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!node().IsScalar()) fail(expected + ", got " + describe(node()));
  const std::string& text = node().Scalar();
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || value < lo ||
      value > hi) {
    fail(expected + ", got '" + text + "'");
  }
  return value;
}

std::string YamlNode::string() const {
  if (!node().IsScalar() || node().Scalar().empty()) fail("a non-empty string, got " + describe(node()));
  return node().Scalar();
}

std::string YamlNode::string_or(const std::string& key, const std::string& fallback) const {
  const auto child = optional(key);
  return child ? child->string() : fallback;
}

bool YamlNode::boolean() const {
  if (node().IsScalar()) {
    const std::string& t = node().Scalar();
    if (t == "true") return true;
    if (t == "false") return false;
  }
  fail("true or false, got " + describe(node()));
}

bool YamlNode::boolean_or(const std::string& key, bool fallback) const {
  const auto child = optional(key);
  return child ? child->boolean() : fallback;
}

std::vector<double> YamlNode::numbers(std::size_t n, double lo, double hi,
                                      std::string_view unit) const {
  if (!node().IsSequence() || node().size() != n) {
    fail("a sequence of " + std::to_string(n) + " numbers " + range_text(lo, hi, unit) + ", got " +
         describe(node()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).number(lo, hi, unit));
  return out;
}

Eigen::Vector3d YamlNode::vector3(double lo, double hi, std::string_view unit) const {
  const auto v = numbers(3, lo, hi, unit);
  return {v[0], v[1], v[2]};
}

Eigen::Isometry3d YamlNode::pose() const {
  allow_only({"xyz", "rpy"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (const auto xyz = optional("xyz")) pose.translation() = xyz->vector3(-1e4, 1e4, "m");
  if (const auto rpy = optional("rpy")) {
    const Eigen::Vector3d a = rpy->vector3(-10.0, 10.0, "rad");
    pose.linear() = (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  return pose;
}

bool field_within(const std::string& field, const std::string& path) {
  const auto starts = [&field](const std::string& prefix) { return field.compare(0, prefix.size(), prefix) == 0; };
  return field == path || starts(path + ".") || starts(path + "[");
}

std::string YamlNode::flow_text() const {
  YAML::Emitter out;
  out << YAML::Flow << node();
  return out.c_str();
}

}  // namespace config
