#include "apps/package_roots.h"

#include <cstdlib>

namespace fs = std::filesystem;

namespace apps {

sim::PackageResolver make_resolver(const std::vector<std::string>& flag_roots, const fs::path& file,
                                   std::shared_ptr<sim::MeshCache> meshes) {
  sim::PackageResolver resolver;
  resolver.set_mesh_cache(std::move(meshes));
  for (const auto& r : flag_roots) resolver.add_root(r);
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    for (const auto& r : sim::PackageResolver::roots_from_env_value(env)) resolver.add_root(r);
  }
  std::error_code ec;
  for (fs::path dir = fs::weakly_canonical(file, ec).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / "package.xml", ec)) {
      resolver.add_root(dir.parent_path());
      break;
    }
    if (dir == dir.parent_path()) break;
  }
  return resolver;
}

}  // namespace apps
