#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/load_error.h"

namespace sim {

// Triangles loaded from a mesh file, all of its sub-meshes flattened into
// the file's frame, in metres.
struct TriangleMesh {
  std::filesystem::path source;                        // the file it came from
  std::vector<Eigen::Vector3f> vertices;               // positions (m)
  std::vector<std::array<std::uint32_t, 3>> triangles; // indices into vertices
  Eigen::Vector3f min = Eigen::Vector3f::Zero();       // bounding box corner (m)
  Eigen::Vector3f max = Eigen::Vector3f::Zero();       // bounding box corner (m)
};

// Loads STL, COLLADA, OBJ (any format assimp reads). Throws config::LoadError when the
// file is missing, unreadable, not a mesh, empty, or has non-finite or absurd
// coordinates; `where` names the referring file and field in that error.
std::shared_ptr<const TriangleMesh> load_mesh(const std::filesystem::path& file, const config::SourceRef& where);

// Meshes loaded once for every load that asks the same cache: a sweep's
// process validates its scenarios first, and each run it forks finds the
// robot's and the world's meshes loaded (assimp's parsing was a fifth to a
// quarter of a short reactive run). An entry is used again only while the
// file's size and modification time are those it was loaded with.
class MeshCache {
 public:
  // As load_mesh, from the cache when the file is unchanged.
  std::shared_ptr<const TriangleMesh> load(const std::filesystem::path& file, const config::SourceRef& where);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::uintmax_t bytes = 0;
    std::filesystem::file_time_type modified;
    std::shared_ptr<const TriangleMesh> mesh;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace sim
