// Where the command line finds its data at run time, relative to its own executable (so
// that a build tree and an installed, relocated package both work) unless the
// environment says otherwise: never a path compiled in from the source tree.
#pragma once

#include <filesystem>
#include <vector>

namespace testbed::app {

// The directory of the running executable (/proc/self/exe); empty when unknown.
std::filesystem::path ExecutableDir();

// Where the project's meshes may be, in order: $TESTBED_ASSETS alone when set and not
// empty; else <bin>/../share/testbed/assets (installed), then <bin>/assets (the build
// tree's link to the repository's assets/).
std::vector<std::filesystem::path> AssetDirCandidates();

// The project's meshes: the first of AssetDirCandidates() that is a directory, else the
// last. A missing directory is reported when a mesh is loaded from it.
std::filesystem::path DefaultAssetDir();

// The directories the project's meshes are looked for in, in order, for the mesh
// directory `assets`: when it is DefaultAssetDir(), the candidates up to it (those before
// it are not directories: the meshes are in none of them), so that a missing mesh's error
// names every place looked at; else `assets` alone (given with --assets).
std::vector<std::filesystem::path> AssetSearchPath(const std::filesystem::path& assets);

}  // namespace testbed::app
