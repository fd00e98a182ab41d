#include "sim/triangle_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>

#include "config/load_error.h"

namespace sim {
namespace {

constexpr float kMaxCoordinate = 1000.0f;  // m; anything larger is a unit mistake

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                 TriangleMesh* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out->triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) append_node(scene, *node.mChildren[c], transform, out);
}

}  // namespace

std::shared_ptr<const TriangleMesh> load_mesh(const std::filesystem::path& file, const config::SourceRef& where) {
  std::error_code ec;
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw config::LoadError(where, "mesh file '" + name + "' does not exist (expected an STL, COLLADA or OBJ file)");
  }
  if (std::filesystem::file_size(file, ec) == 0) {
    throw config::LoadError(where, "mesh file '" + name + "' is empty");
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw config::LoadError(where,
                    "'" + name + "' is not a readable mesh (assimp: " + importer.GetErrorString() + ")");
  }
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = file;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), mesh.get());
  if (mesh->triangles.empty()) {
    throw config::LoadError(where, "mesh '" + name + "' holds no triangles");
  }
  mesh->min = mesh->max = mesh->vertices.front();
  for (const auto& v : mesh->vertices) {
    if (!v.allFinite() || v.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      throw config::LoadError(where,
                      "mesh '" + name + "' has a non-finite or absurd coordinate (expected metres within 1 km)");
    }
    mesh->min = mesh->min.cwiseMin(v);
    mesh->max = mesh->max.cwiseMax(v);
  }
  return mesh;
}

std::shared_ptr<const TriangleMesh> MeshCache::load(const std::filesystem::path& file, const config::SourceRef& where) {
  std::error_code size_error, time_error;
  const std::uintmax_t bytes = std::filesystem::file_size(file, size_error);
  const auto modified = std::filesystem::last_write_time(file, time_error);
  // A file that cannot be stat'ed is for load_mesh to report.
  if (size_error || time_error) return load_mesh(file, where);
  Entry& e = entries_[file.string()];
  if (!e.mesh || e.bytes != bytes || e.modified != modified) e = Entry{bytes, modified, load_mesh(file, where)};
  return e.mesh;
}

}  // namespace sim
