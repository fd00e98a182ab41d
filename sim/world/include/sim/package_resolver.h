#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/load_error.h"
#include "sim/triangle_mesh.h"

namespace sim {

// Resolves the URIs that URDF and world files use for meshes and models:
//   package://NAME/rel/path  against the search roots (ROS convention: a
//                            package is a folder with a package.xml naming it)
//   file:///abs/path         only inside a package found on the roots
//   rel/path                 against the referring file's folder, and only
//                            inside that file's package (or folder)
// A path that escapes its package root (../.., symlinks) is an error.
class PackageResolver {
 public:
  PackageResolver() = default;
  explicit PackageResolver(std::vector<std::filesystem::path> roots);

  // Roots from the ROS_PACKAGE_PATH convention (colon-separated), as given.
  static std::vector<std::filesystem::path> roots_from_env_value(const std::string& value);

  void add_root(const std::filesystem::path& root);
  const std::vector<std::filesystem::path>& roots() const { return roots_; }

  // Relative URIs resolve against the folder of `where.file`; `where` also
  // goes into the error when resolution fails.
  std::filesystem::path resolve(const std::string& uri, const config::SourceRef& where) const;

  // The folder of package NAME, or empty when none of the roots holds it.
  std::filesystem::path find_package(const std::string& name) const;

  // Meshes the loaders resolve are read through `cache` when one is set
  // (shared: the resolvers of one process may share one).
  void set_mesh_cache(std::shared_ptr<MeshCache> cache) { meshes_ = std::move(cache); }
  std::shared_ptr<const TriangleMesh> load_mesh(const std::filesystem::path& file, const config::SourceRef& where) const {
    return meshes_ ? meshes_->load(file, where) : sim::load_mesh(file, where);
  }

 private:
  std::vector<std::filesystem::path> roots_;
  std::shared_ptr<MeshCache> meshes_;
};

}  // namespace sim
