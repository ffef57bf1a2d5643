// Child processes without a shell: arguments passed as they are, exit codes and signals,
// stdin piped, output to files, a missing program told apart, a dead reader survived.
#include "common/subprocess.h"

#include <gtest/gtest.h>

#include <csignal>
#include <string>
#include <vector>

#include "tests/test_files.h"

namespace testbed::common {
namespace {

namespace fs = std::filesystem;

TEST(Subprocess, ExitCodesAndSignals) {
  EXPECT_EQ(Subprocess({{"true"}}).Wait(), 0);
  EXPECT_EQ(Subprocess({{"sh", "-c", "exit 7"}}).Wait(), 7);
  EXPECT_EQ(Subprocess({{"sh", "-c", "kill -TERM $$"}}).Wait(), 128 + SIGTERM);
}

TEST(Subprocess, ArgumentsReachTheProgramAsTheyAre) {
  const fs::path dir = testing_files::FreshDir("subprocess", "args", true);
  const fs::path out = dir / "out.txt";
  // No shell in between: quotes, spaces and $ arrive untouched.
  Subprocess p({{"printf", "%s|", "a b", "'q'", "$HOME"}, false, out, std::nullopt});
  ASSERT_EQ(p.Wait(), 0);
  EXPECT_EQ(testing_files::Slurp(out), "a b|'q'|$HOME|");
  fs::remove_all(dir);
}

TEST(Subprocess, StdinPipeAndStderrFile) {
  const fs::path dir = testing_files::FreshDir("subprocess", "pipe", true);
  Subprocess cat({{"sh", "-c", "cat; echo oops >&2"}, true, dir / "out", dir / "err"});
  const std::string text = "hello\nworld\n";
  ASSERT_TRUE(cat.Write(text.data(), text.size()));
  EXPECT_EQ(cat.Wait(), 0);
  EXPECT_EQ(testing_files::Slurp(dir / "out"), text);
  EXPECT_EQ(testing_files::Slurp(dir / "err"), "oops\n");
  fs::remove_all(dir);
}

TEST(Subprocess, RunsInTheWorkingDirectoryAskedFor) {
  const fs::path dir = testing_files::FreshDir("subprocess", "cwd", true);
  fs::create_directories(dir / "inner");
  // The output file is opened before the change of directory: relative to ours.
  Subprocess pwd({{"sh", "-c", "pwd; echo x > here.txt"}, false, dir / "out", std::nullopt, dir / "inner"});
  ASSERT_EQ(pwd.Wait(), 0);
  EXPECT_EQ(testing_files::Slurp(dir / "out"), fs::canonical(dir / "inner").string() + "\n");
  EXPECT_TRUE(fs::exists(dir / "inner" / "here.txt"));
  fs::remove_all(dir);
}

TEST(Subprocess, AMissingProgramIsToldApart) {
  EXPECT_THROW(Subprocess({{"testbed-no-such-program"}}), ProgramNotFound);
}

TEST(Subprocess, AReaderThatStoppedIsAFailedWriteNotASignal) {
  Subprocess quits({{"true"}, true, std::nullopt, std::nullopt});
  const std::vector<char> block(1 << 20, 'x');
  bool ok = true;
  for (int i = 0; i < 8 && ok; ++i) ok = quits.Write(block.data(), block.size());
  EXPECT_FALSE(ok);  // and this process is still here
  EXPECT_EQ(quits.Wait(), 0);
}

}  // namespace
}  // namespace testbed::common
