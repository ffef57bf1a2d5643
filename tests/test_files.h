// File helpers shared by the tests: a whole file's bytes, a fresh scratch directory, and
// a shell command's exit code and output.
#pragma once

#include <algorithm>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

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

struct CommandResult {
  int code;         // exit code; -1 when killed by a signal
  std::string out;  // stdout and stderr
};

// Runs `command` in the shell, its stderr merged into its stdout.
inline CommandResult Capture(const std::string& command) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// The YAML files under the repository's scenes/: the scenes (everything but the sweep
// files directly in scenes/sweeps/; their base scenes lie in scenes/sweeps/bases/), or
// the sweep files. Sorted.
inline std::vector<std::filesystem::path> RepositoryYaml(const std::filesystem::path& source_dir, bool sweeps) {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path root = source_dir / "scenes";
  if (!std::filesystem::is_directory(root)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    const bool sweep = entry.path().parent_path() == root / "sweeps";
    if (sweep == sweeps) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace testbed::testing_files
