#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "sim/package_resolver.h"

namespace apps {

// The package search path, in order: --package-path flags, ROS_PACKAGE_PATH,
// then the folder holding the package of `file` (so a file can always name
// its own package).
sim::PackageResolver make_resolver(const std::vector<std::string>& flag_roots, const std::filesystem::path& file);

}  // namespace apps
