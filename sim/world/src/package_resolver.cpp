#include "sim/package_resolver.h"

#include <tinyxml.h>

#include <sstream>

#include "config/load_error.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

// The <name> in a package.xml, or the folder name when the file has none.
std::string package_name(const fs::path& dir) {
  TiXmlDocument doc((dir / "package.xml").string());
  if (doc.LoadFile()) {
    const TiXmlElement* root = doc.RootElement();
    const TiXmlElement* name = root ? root->FirstChildElement("name") : nullptr;
    if (name && name->GetText()) return name->GetText();
  }
  return dir.filename().string();
}

bool is_inside(const fs::path& path, const fs::path& root) {
  const auto mismatch = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return mismatch.first == root.end();
}

// The nearest folder at or above `dir` that holds a package.xml.
fs::path enclosing_package(const fs::path& dir) {
  for (fs::path d = dir; !d.empty(); d = d.parent_path()) {
    if (fs::exists(d / "package.xml")) return d;
    if (d == d.parent_path()) break;
  }
  return {};
}

fs::path canonical_or_throw(const fs::path& path, const config::SourceRef& where, const std::string& uri) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  if (ec) throw config::LoadError(where, "cannot resolve '" + uri + "': " + ec.message());
  return canonical;
}

}  // namespace

PackageResolver::PackageResolver(std::vector<fs::path> roots) {
  for (const auto& r : roots) add_root(r);
}

std::vector<fs::path> PackageResolver::roots_from_env_value(const std::string& value) {
  std::vector<fs::path> out;
  std::stringstream stream(value);
  std::string item;
  while (std::getline(stream, item, ':')) {
    if (!item.empty()) out.emplace_back(item);
  }
  return out;
}

void PackageResolver::add_root(const fs::path& root) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(root, ec);
  roots_.push_back(ec ? root : canonical);
}

fs::path PackageResolver::find_package(const std::string& name) const {
  for (const auto& root : roots_) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    if (fs::exists(root / "package.xml") && package_name(root) == name) return root;
    // ROS searches below each root; three levels of folders keep the walk
    // cheap, and hidden folders (.git) are skipped.
    for (auto it = fs::recursive_directory_iterator(root, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it.depth() >= 2 || it->path().filename().string().starts_with(".")) it.disable_recursion_pending();
      if (it->is_directory() && fs::exists(it->path() / "package.xml") &&
          package_name(it->path()) == name) {
        return fs::weakly_canonical(it->path());
      }
    }
  }
  return {};
}

fs::path PackageResolver::resolve(const std::string& uri, const config::SourceRef& where) const {
  const fs::path referring_file(where.file);
  if (uri.empty()) throw config::LoadError(where, "empty URI (expected a path or package:// URI)");
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";

  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) {
      throw config::LoadError(where, "malformed URI '" + uri + "' (expected package://NAME/path)");
    }
    const std::string name = rest.substr(0, slash);
    const fs::path package = find_package(name);
    if (package.empty()) {
      std::string roots;
      for (const auto& r : roots_) roots += (roots.empty() ? "" : ":") + r.string();
      throw config::LoadError(where,
                      "package '" + name + "' not found on the package path [" + roots +
                          "] (expected a folder with a package.xml; add its parent with "
                          "--package-path or ROS_PACKAGE_PATH)");
    }
    const fs::path resolved = canonical_or_throw(package / rest.substr(slash + 1), where, uri);
    if (!is_inside(resolved, package)) {
      throw config::LoadError(where, "'" + uri + "' escapes its package root " + package.string());
    }
    return resolved;
  }

  if (uri.rfind(kFile, 0) == 0) {
    const fs::path resolved = canonical_or_throw(fs::path(uri.substr(kFile.size())), where, uri);
    for (const auto& root : roots_) {
      if (is_inside(resolved, root)) return resolved;
    }
    throw config::LoadError(where, "'" + uri + "' lies outside every package root");
  }

  if (uri.find("://") != std::string::npos) {
    throw config::LoadError(where, "unsupported URI scheme in '" + uri + "' (expected package://, file:// or a relative path)");
  }
  const fs::path base_dir = canonical_or_throw(referring_file.parent_path().empty() ? fs::path(".") : referring_file.parent_path(), where, uri);
  const fs::path target = fs::path(uri);
  if (target.is_absolute()) {
    throw config::LoadError(where, "absolute path '" + uri + "' (expected a path relative to the file, or package://)");
  }
  const fs::path resolved = canonical_or_throw(base_dir / target, where, uri);
  fs::path allowed = enclosing_package(base_dir);
  if (allowed.empty()) allowed = base_dir;
  if (!is_inside(resolved, allowed)) {
    throw config::LoadError(where, "'" + uri + "' escapes its package root " + allowed.string());
  }
  return resolved;
}

}  // namespace sim
