// File helpers shared by the tests: a whole file's bytes, and a fresh scratch directory.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace testbed::testing_files {

inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// <tmp>/testbed_<prefix>_<name>_<pid>, emptied; created when `create`.
inline std::filesystem::path FreshDir(const std::string& prefix, const std::string& name, bool create) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("testbed_" + prefix + "_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace testbed::testing_files
