// A triangle mesh as the renderer draws it: interleaved positions (m, in the mesh's own
// unit frame) and unit normals, indexed triangles. Loaded with assimp from OBJ, glTF or
// any format assimp reads.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace testbed::render {

struct Mesh {
  std::vector<float> vertices;        // x, y, z, nx, ny, nz per vertex
  std::vector<std::uint32_t> indices; // three per triangle
};

// Throws std::runtime_error naming the file when it is missing, unreadable, or holds no
// triangles. All meshes of the file are merged.
Mesh LoadMesh(const std::filesystem::path& path);

}  // namespace testbed::render
