// File helpers shared by the tests: a whole file's bytes, a fresh scratch directory, and
// a shell command's exit code and output.
#pragma once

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

}  // namespace testbed::testing_files
