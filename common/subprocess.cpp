#include "common/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string_view>

extern char** environ;

namespace testbed::common {
namespace {

// File actions that close themselves.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

// SIGPIPE ignored while it lives.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() : previous_(std::signal(SIGPIPE, SIG_IGN)) {}
  ~IgnoreSigpipe() { std::signal(SIGPIPE, previous_); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  void (*previous_)(int);
};

// Ours with `overrides` (NAME=VALUE) in place of the entries of the same names.
std::vector<std::string> Environment(const std::vector<std::string>& overrides) {
  std::vector<std::string> env;
  const auto overridden = [&overrides](std::string_view entry) {
    const std::string_view name = entry.substr(0, entry.find('='));
    for (const std::string& o : overrides) {
      if (std::string_view(o).substr(0, o.find('=')) == name) return true;
    }
    return false;
  };
  for (char** e = environ; *e; ++e) {
    if (!overridden(*e)) env.emplace_back(*e);
  }
  env.insert(env.end(), overrides.begin(), overrides.end());
  return env;
}

}  // namespace

Subprocess::Subprocess(const Options& options) {
  if (options.argv.empty()) throw std::invalid_argument("Subprocess: no program");
  int pipe_fds[2] = {-1, -1};
  if (options.pipe_stdin && pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error("cannot start " + options.argv[0] + ": no pipe (" + std::strerror(errno) + ")");
  }
  FileActions actions;
  if (options.pipe_stdin) {
    posix_spawn_file_actions_adddup2(actions.get(), pipe_fds[0], 0);
  } else {
    posix_spawn_file_actions_addopen(actions.get(), 0, "/dev/null", O_RDONLY, 0);
  }
  // The paths must outlive the spawn: the file actions keep pointers to them.
  const std::string out = options.stdout_file ? options.stdout_file->string() : "";
  const std::string err = options.stderr_file ? options.stderr_file->string() : "";
  if (options.stdout_file) {
    posix_spawn_file_actions_addopen(actions.get(), 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (options.stderr_file) {
    posix_spawn_file_actions_addopen(actions.get(), 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  // Last, so that the files above are opened relative to our directory.
  const std::string dir = options.working_dir ? options.working_dir->string() : "";
  if (options.working_dir) posix_spawn_file_actions_addchdir_np(actions.get(), dir.c_str());
  std::vector<char*> argv;
  for (const std::string& a : options.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::vector<std::string> env_text = Environment(options.environment);
  std::vector<char*> env;
  for (const std::string& e : env_text) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  const int failed = posix_spawnp(&pid_, argv[0], actions.get(), nullptr, argv.data(), env.data());
  if (options.pipe_stdin) close(pipe_fds[0]);
  if (failed != 0) {
    if (options.pipe_stdin) close(pipe_fds[1]);
    const std::string why = options.argv[0] + " could not be started (" + std::strerror(failed) + ")";
    if (failed == ENOENT || failed == EACCES) throw ProgramNotFound(why);
    throw std::runtime_error(why);
  }
  stdin_fd_ = options.pipe_stdin ? pipe_fds[1] : -1;
}

Subprocess::~Subprocess() {
  if (!status_) Wait();
}

bool Subprocess::Write(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  const IgnoreSigpipe guard;
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

int Subprocess::Wait() {
  if (status_) return *status_;
  if (stdin_fd_ >= 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
  }
  int status = 0;
  pid_t waited;
  while ((waited = waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  if (waited < 0) {
    status_ = 128;
  } else if (WIFEXITED(status)) {
    status_ = WEXITSTATUS(status);
  } else {
    status_ = 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  }
  return *status_;
}

}  // namespace testbed::common
