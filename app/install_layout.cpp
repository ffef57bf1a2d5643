#include "app/install_layout.h"

#include <cstdlib>
#include <system_error>

namespace testbed::app {

std::filesystem::path ExecutableDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::filesystem::path DefaultAssetDir() {
  if (const char* env = std::getenv("TESTBED_ASSETS"); env != nullptr && *env != '\0') {
    return env;
  }
  const std::filesystem::path bin = ExecutableDir();
  const std::filesystem::path installed = bin.parent_path() / "share" / "testbed" / "assets";
  std::error_code ec;
  if (std::filesystem::is_directory(installed, ec)) return installed;
  return bin / "assets";
}

}  // namespace testbed::app
