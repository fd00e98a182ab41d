#pragma once
#include <filesystem>
#include <string>

#include "sim/package_resolver.h"

namespace sim::test {

// The repository checkout (compiled in by CMake).
std::filesystem::path source_dir();
// Resolver over the repository's robots/ and worlds/ packages.
PackageResolver repo_resolver();
// A fresh empty folder under the build's temp area, unique per test.
std::filesystem::path scratch_dir(const std::string& name);
// Writes `text` to `dir/name` and returns the path.
std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text);

}  // namespace sim::test
