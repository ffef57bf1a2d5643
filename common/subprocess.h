// A child process started without a shell (posix_spawnp): the argument vector as given,
// standard input from a pipe the parent writes to or from /dev/null, standard output and
// error to files or inherited. gnuplot and ffmpeg run through it.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace testbed::common {

// argv[0] is not on PATH (or not executable).
class ProgramNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Subprocess {
 public:
  struct Options {
    std::vector<std::string> argv;  // argv[0] looked up in PATH
    bool pipe_stdin = false;        // false: /dev/null
    std::optional<std::filesystem::path> stdout_file;  // nothing: inherited
    std::optional<std::filesystem::path> stderr_file;  // nothing: inherited
    std::optional<std::filesystem::path> working_dir;  // nothing: ours
    // NAME=VALUE entries set in the child's environment over ours (e.g. TZ=UTC).
    std::vector<std::string> environment;
  };

  // Throws ProgramNotFound, or std::runtime_error for any other failure to start.
  explicit Subprocess(const Options& options);
  // Closes stdin and waits: no child outlives its owner.
  ~Subprocess();
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  // Writes all `size` bytes to the child's stdin; false when it stopped reading (EPIPE:
  // SIGPIPE is ignored meanwhile, so a dead child cannot kill us).
  bool Write(const void* data, std::size_t size);

  // Closes stdin and waits; the exit code, or 128 + the signal that ended the child.
  int Wait();

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  std::optional<int> status_;
};

}  // namespace testbed::common
