#include "app/install_layout.h"

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace testbed::app {

std::filesystem::path ExecutableDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::vector<std::filesystem::path> AssetDirCandidates() {
  if (const char* env = std::getenv("TESTBED_ASSETS"); env != nullptr && *env != '\0') {
    return {env};
  }
  const std::filesystem::path bin = ExecutableDir();
  return {bin.parent_path() / "share" / "testbed" / "assets", bin / "assets"};
}

std::filesystem::path DefaultAssetDir() {
  const std::vector<std::filesystem::path> candidates = AssetDirCandidates();
  for (const std::filesystem::path& dir : candidates) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec)) return dir;
  }
  return candidates.back();
}

std::vector<std::filesystem::path> AssetSearchPath(const std::filesystem::path& assets) {
  if (assets != DefaultAssetDir()) return {assets};
  std::vector<std::filesystem::path> candidates = AssetDirCandidates();
  candidates.erase(std::find(candidates.begin(), candidates.end(), assets) + 1, candidates.end());
  return candidates;
}

}  // namespace testbed::app
