#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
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

}  // namespace sim
