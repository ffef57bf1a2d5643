// Whole-or-nothing files under real faults: a file-size limit (EFBIG, as `prlimit --fsize`
// gives) and a full device (/dev/full: ENOSPC). The target is never left half-written.
#include "common/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/test_files.h"

namespace testbed::common {
namespace {

namespace fs = std::filesystem;

// Runs `body` in a child process whose files may grow to `limit` bytes (writes beyond
// fail with EFBIG once SIGXFSZ is ignored, as the command line does); its exit code.
template <class Body>
int WithFileSizeLimit(rlim_t limit, Body body) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit r{limit, limit};
    setrlimit(RLIMIT_FSIZE, &r);
    _exit(body());
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(WriteFileAtomically, WritesTheWholeContent) {
  const fs::path dir = testing_files::FreshDir("atomic", "whole", true);
  const std::string content(1 << 20, 'x');
  WriteFileAtomically(dir / "f", content);
  EXPECT_EQ(testing_files::Slurp(dir / "f"), content);
  EXPECT_FALSE(fs::exists(dir / "f.partial"));
}

TEST(WriteFileAtomically, AFileTooLargeLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = testing_files::FreshDir("atomic", "efbig", true);
  std::ofstream(dir / "metrics.json") << "old";
  const int code = WithFileSizeLimit(4096, [&] {
    try {
      WriteFileAtomically(dir / "metrics.json", std::string(10000, 'x'));
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      return what.find("File too large") != std::string::npos &&
                     what.find("metrics.json") != std::string::npos
                 ? 0
                 : 2;
    }
    return 1;  // no error reported: a silent half-written file
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(testing_files::Slurp(dir / "metrics.json"), "old");
  EXPECT_FALSE(fs::exists(dir / "metrics.json.partial"));
}

TEST(WriteFileAtomically, RefusesToWriteThroughALinkedTemporary) {
  const fs::path dir = testing_files::FreshDir("atomic", "link", true);
  std::ofstream(dir / "elsewhere") << "precious";
  fs::create_symlink(dir / "elsewhere", dir / "f.partial");
  EXPECT_THROW(WriteFileAtomically(dir / "f", "x"), std::runtime_error);
  EXPECT_EQ(testing_files::Slurp(dir / "elsewhere"), "precious");
}

TEST(WriteFileChecked, AFullDeviceIsAnError) {
  try {
    WriteFileChecked("/dev/full", "x");
    FAIL() << "a write to /dev/full succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists("/dev/full"));  // never removed: it was not ours
}

}  // namespace
}  // namespace testbed::common
