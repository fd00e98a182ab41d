#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// yaml-cpp stays out of this header: it is among the heaviest a file can
// include, and nearly every file of the project reads a config.
namespace YAML {
class Node;
}

namespace config {

// A YAML node that knows where it came from, so that every read can fail
// with file:line, the dotted field path and what was expected. All numeric
// reads reject NaN, infinities and values outside the caller's range.
class YamlNode {
 public:
  // Parses a file whose top level must be a mapping.
  static YamlNode load_file(const std::filesystem::path& file);

  // Parses a value given outside any file (a command-line override): its
  // errors name `origin` (e.g. "--set duration=abc") and no line.
  // @throws LoadError for malformed YAML.
  static YamlNode from_text(const std::string& text, const std::string& origin, const std::string& path);

  YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);

  // Replaces (or adds) the value at a field path below this mapping, as the
  // loaders name fields: "stack.viewpoint.tracker.trim_fraction",
  // "events[2].at", "trials.seeds[0]". Missing mappings on the way are
  // added (an optional section the file leaves out); list elements must
  // exist. Whether the key and value are valid is the loader's to say, as
  // for the file's own. @throws LoadError naming `origin` and the part of
  // the path that cannot be followed (a malformed path, an index past the
  // end, a value where a mapping or a list is needed). Returns the path of
  // the outermost field it wrote: the first one it added, or `path` itself.
  std::string set_path(const std::string& path, const YamlNode& value, const std::string& origin) const;

  bool has(const std::string& key) const;
  YamlNode operator[](const std::string& key) const;  // required field
  std::optional<YamlNode> optional(const std::string& key) const;
  // Rejects any key not listed, naming the ones that are allowed.
  void allow_only(std::initializer_list<std::string_view> keys) const;
  std::vector<std::string> keys() const;  // in file order; requires a mapping

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  std::size_t size() const;           // elements of a sequence
  YamlNode at(std::size_t i) const;   // element of a sequence

  double number(double lo, double hi, std::string_view unit) const;
  double number_or(const std::string& key, double fallback, double lo, double hi,
                   std::string_view unit) const;
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  std::string string() const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool boolean() const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // A sequence of exactly n numbers in [lo, hi].
  std::vector<double> numbers(std::size_t n, double lo, double hi, std::string_view unit) const;
  Eigen::Vector3d vector3(double lo, double hi, std::string_view unit) const;
  // {xyz: [x, y, z], rpy: [roll, pitch, yaw]}, both optional.
  Eigen::Isometry3d pose() const;

  [[noreturn]] void fail(const std::string& expected) const;

  // The value as one line of YAML flow text ({a: 1, b: [2, 3]}), as an
  // override passes a whole section on (`--set stack=...`).
  std::string flow_text() const;

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  int line() const;  // 1-based
  std::filesystem::path directory() const;
  // The value as a file or folder path: an absolute one as it is, a
  // relative one taken from this file's folder (as every file a YAML file
  // names: scenarios, package roots, bags, goldens).
  std::filesystem::path file_path() const;

 private:
  const YAML::Node& node() const { return *node_; }  // read-only: yaml-cpp's const reads add no keys

  std::shared_ptr<YAML::Node> node_;  // a handle on the tree shared with the root
  std::shared_ptr<const std::string> file_;
  std::string path_;
  bool has_lines_ = true;  // false for values that come from no file
};

// Whether a field path names `path` or a field inside it ("a.b" is within
// "a", "a[2].c" within "a[2]"; "ab" is not within "a"): an error about what
// set_path wrote, rather than about a section above it.
bool field_within(const std::string& field, const std::string& path);

}  // namespace config
