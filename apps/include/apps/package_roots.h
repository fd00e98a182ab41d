#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/package_resolver.h"

namespace apps {

// The package search path, in order: --package-path flags, ROS_PACKAGE_PATH,
// then the folder holding the package of `file` (so a file can always name
// its own package). Meshes are read through `meshes` when given (a sweep's,
// shared by its validation and every run it forks).
sim::PackageResolver make_resolver(const std::vector<std::string>& flag_roots, const std::filesystem::path& file,
                                   std::shared_ptr<sim::MeshCache> meshes = nullptr);

}  // namespace apps
