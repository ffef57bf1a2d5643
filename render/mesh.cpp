#include "render/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

namespace testbed::render {

Mesh LoadMesh(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw std::runtime_error("mesh '" + path.string() + "': no such file");
  if (!std::filesystem::is_regular_file(status)) {
    throw std::runtime_error("mesh '" + path.string() + "': not a regular file");
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mNumMeshes == 0) {
    throw std::runtime_error("mesh '" + path.string() + "': cannot read it (" +
                             importer.GetErrorString() + ")");
  }
  Mesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(out.vertices.size() / 6);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[v] : aiVector3D(0, 0, 1);
      for (float c : {p.x, p.y, p.z, n.x, n.y, n.z}) {
        if (!std::isfinite(c)) throw std::runtime_error("mesh '" + path.string() + "': non-finite vertex data");
      }
      out.vertices.insert(out.vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          throw std::runtime_error("mesh '" + path.string() + "': a face indexes past the vertices");
        }
        out.indices.push_back(base + face.mIndices[k]);
      }
    }
  }
  if (out.indices.empty()) throw std::runtime_error("mesh '" + path.string() + "': no triangles");
  return out;
}

}  // namespace testbed::render
