// OutputDirectory: a run replaces only a directory the testbed marked, whole; it never
// writes into, or deletes from, what it did not make.
#include "outputs/output_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_issue.h"
#include "tests/test_files.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;
using testing_files::Slurp;

fs::path Scratch(const std::string& name) { return testing_files::FreshDir("outdir", name, true); }

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

fs::path StagingOf(const fs::path& dir) {
  return dir.parent_path() / ("." + dir.filename().string() + ".testbed-staging");
}

TEST(OutputDirectory, AFreshDirectoryGetsTheOutputsAndTheMark) {
  const fs::path out = Scratch("fresh") / "run";
  OutputDirectory dir = OutputDirectory::Claim(out);
  EXPECT_FALSE(fs::exists(out));  // nothing in place until the commit
  Write(dir.staging() / "metrics.json", "{}");
  Write(dir.staging() / "plots" / "route.svg", "<svg/>");
  EXPECT_EQ(dir.Shown(dir.staging() / "plots" / "route.svg"), out / "plots" / "route.svg");
  EXPECT_EQ(dir.Commit(), "");
  EXPECT_EQ(Slurp(out / "metrics.json"), "{}");
  const std::string mark = Slurp(out / kOutputMark);
  EXPECT_NE(mark.find("\nmetrics.json\n"), std::string::npos) << mark;
  EXPECT_NE(mark.find("\nplots/route.svg\n"), std::string::npos) << mark;
  EXPECT_NE(mark.find("\nplots\n"), std::string::npos) << mark;
  EXPECT_FALSE(fs::exists(StagingOf(out)));
}

TEST(OutputDirectory, ASecondRunReplacesTheFirstWhole) {
  const fs::path out = Scratch("replace") / "run";
  {
    OutputDirectory first = OutputDirectory::Claim(out);
    Write(first.staging() / "trajectory.csv", "old");
    Write(first.staging() / "frames" / "frame_000001.png", "old");
    first.Commit();
  }
  OutputDirectory second = OutputDirectory::Claim(out);
  Write(second.staging() / "metrics.json", "new");
  EXPECT_EQ(second.Commit(), "");
  EXPECT_EQ(Slurp(out / "metrics.json"), "new");
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));  // no stale file beside the new ones
  EXPECT_FALSE(fs::exists(out / "frames"));
  EXPECT_FALSE(fs::exists(StagingOf(out)));
}

TEST(OutputDirectory, AnUncommittedRunLeavesTheOldOutputs) {
  const fs::path out = Scratch("failed") / "run";
  {
    OutputDirectory first = OutputDirectory::Claim(out);
    Write(first.staging() / "metrics.json", "old");
    first.Commit();
  }
  {
    OutputDirectory failed = OutputDirectory::Claim(out);
    Write(failed.staging() / "metrics.json", "half");
  }  // e.g. ffmpeg failed: no commit
  EXPECT_EQ(Slurp(out / "metrics.json"), "old");
  EXPECT_FALSE(fs::exists(StagingOf(out)));
}

TEST(OutputDirectory, RefusesADirectoryItDidNotMake) {
  const fs::path out = Scratch("foreign") / "mine";
  Write(out / "thesis.tex", "precious");
  try {
    OutputDirectory::Claim(out);
    FAIL() << "claimed a directory without the mark";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not empty and was not written by the testbed"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Slurp(out / "thesis.tex"), "precious");
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  // A file is no directory; an empty directory is fine.
  Write(out.parent_path() / "file", "x");
  EXPECT_THROW(OutputDirectory::Claim(out.parent_path() / "file"), config::InputError);
  fs::create_directories(out.parent_path() / "empty");
  EXPECT_NO_THROW(OutputDirectory::Claim(out.parent_path() / "empty"));
}

TEST(OutputDirectory, KeepsFilesSomeoneAddedToAnOldRun) {
  const fs::path out = Scratch("added") / "run";
  {
    OutputDirectory first = OutputDirectory::Claim(out);
    Write(first.staging() / "metrics.json", "old");
    first.Commit();
  }
  Write(out / "notes.txt", "mine");
  OutputDirectory second = OutputDirectory::Claim(out);
  Write(second.staging() / "metrics.json", "new");
  const std::string warning = second.Commit();
  EXPECT_NE(warning.find("did not write"), std::string::npos) << warning;
  EXPECT_EQ(Slurp(out / "metrics.json"), "new");
  EXPECT_FALSE(fs::exists(out / "notes.txt"));
  EXPECT_EQ(Slurp(StagingOf(out) / "notes.txt"), "mine");  // kept, not deleted
  EXPECT_FALSE(fs::exists(StagingOf(out) / "metrics.json"));
  // That leftover is not the testbed's, so the next run asks for it to be moved.
  EXPECT_THROW(OutputDirectory::Claim(out), config::InputError);
}

TEST(OutputDirectory, RemovesTheStagingOfAKilledRun) {
  const fs::path out = Scratch("killed") / "run";
  const fs::path staging = StagingOf(out);
  Write(staging / kOutputMark, "# testbed\n");
  Write(staging / "video.mp4.partial", "half");
  OutputDirectory dir = OutputDirectory::Claim(out);
  EXPECT_FALSE(fs::exists(staging / "video.mp4.partial"));
  dir.Commit();
  EXPECT_FALSE(fs::exists(out / "video.mp4.partial"));
}

TEST(OutputDirectory, TrailingSlashAndTheRoot) {
  const fs::path base = Scratch("slash");
  OutputDirectory dir = OutputDirectory::Claim(base.string() + "/run/");
  EXPECT_EQ(dir.staging(), base / ".run.testbed-staging");
  EXPECT_THROW(OutputDirectory::Claim("/"), config::InputError);
}

}  // namespace
}  // namespace testbed::outputs
