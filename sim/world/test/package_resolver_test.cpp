#include "sim/package_resolver.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testing/test_paths.h"

namespace fs = std::filesystem;

namespace sim {
namespace {

TEST(PackageResolver, FindsPackagesByTheirPackageXmlName) {
  const PackageResolver r = test::repo_resolver();
  EXPECT_EQ(r.find_package("pioneer3dx"), fs::weakly_canonical(test::source_dir() / "robots/pioneer3dx"));
  EXPECT_EQ(r.find_package("nodsim_worlds"), fs::weakly_canonical(test::source_dir() / "worlds"));
  EXPECT_TRUE(r.find_package("not_a_package").empty());
}

TEST(PackageResolver, ResolvesPackageFileAndRelativeUris) {
  const PackageResolver r = test::repo_resolver();
  const fs::path urdf = test::source_dir() / "robots/pioneer3dx/urdf/pioneer3dx.urdf";
  const fs::path mesh = fs::weakly_canonical(test::source_dir() / "robots/pioneer3dx/meshes/wheel.obj");
  EXPECT_EQ(r.resolve("package://pioneer3dx/meshes/wheel.obj", {urdf.string(), 1, "f"}), mesh);
  EXPECT_EQ(r.resolve("../meshes/wheel.obj", {urdf.string(), 1, "f"}), mesh);
  EXPECT_EQ(r.resolve("file://" + mesh.string(), {urdf.string(), 1, "f"}), mesh);
  EXPECT_THROW(r.resolve("http://example.invalid/x.stl", {urdf.string(), 1, "f"}), config::LoadError);
  EXPECT_THROW(r.resolve("package://pioneer3dx", {urdf.string(), 1, "f"}), config::LoadError);
}

TEST(PackageResolver, ReadsRosPackagePathTheRosWay) {
  const auto roots = PackageResolver::roots_from_env_value("/a/b::/c:");
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0], fs::path("/a/b"));
  EXPECT_EQ(roots[1], fs::path("/c"));
}

TEST(PackageResolver, SearchesThreeLevelsOfFoldersBelowEachRoot) {
  const fs::path root = test::scratch_dir("ws");
  test::write_file(root / "ws/src/group/deep_pkg", "package.xml", "<package format=\"2\"><name>deep</name></package>");
  EXPECT_TRUE(PackageResolver({root}).find_package("deep").empty());          // four levels below
  EXPECT_FALSE(PackageResolver({root / "ws"}).find_package("deep").empty());  // three levels below
}

}  // namespace
}  // namespace sim
