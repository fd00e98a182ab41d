#include "testing/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;

namespace sim::test {

fs::path source_dir() { return fs::path(NODSIM_SOURCE_DIR); }

PackageResolver repo_resolver() { return PackageResolver({source_dir() / "robots", source_dir() / "worlds"}); }

fs::path scratch_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "nodsim_test" /
                       (std::string(info ? info->test_suite_name() : "x") + "." + (info ? info->name() : "x")) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path path = dir / name;
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace sim::test
