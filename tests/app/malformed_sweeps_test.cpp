// The malformed-sweep corpus (tests/sweep/malformed_sweeps.txt): every case makes `testbed
// sweep check` and `testbed sweep run` exit 2 with FILE:LINE:COLUMN: KEY: MESSAGE at the
// marked place and write nothing. Plus what a sweep's base scene may not be.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/test_corpus.h"
#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;
using Result = testbed::testing_files::CommandResult;
using testbed::testing_files::Capture;

using Case = testbed::testing_files::CorpusCase;

std::vector<Case> Corpus() {
  return testbed::testing_files::ReadCorpus(std::string(TESTBED_SOURCE_DIR) + "/tests/sweep/malformed_sweeps.txt");
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(MalformedSweeps, TheCorpusIsLargeAndEveryCaseHasItsPlace) {
  const std::vector<Case> cases = Corpus();
  EXPECT_GE(cases.size(), 60u);
  for (const Case& c : cases) EXPECT_GT(c.line, 0) << c.id << " has no '@'";
}

TEST(MalformedSweeps, EachIsExitTwoAtItsPlaceWithNothingWritten) {
  const fs::path dir = testbed::testing_files::FreshDir("malformed", "sweeps", true);
  fs::copy_file(fs::path(TESTBED_SOURCE_DIR) / "scenes/paper/constant-velocity-ppf.yaml", dir / "base.yaml");
  for (const Case& c : Corpus()) {
    const fs::path sweep = dir / "sweep.yaml";
    std::ofstream(sweep, std::ios::trunc) << c.text;
    const std::string place =
        std::string("sweep.yaml:") + std::to_string(c.line) + ":" + std::to_string(c.column) + ": " + c.key + ": ";
    for (const std::string command : {"sweep check", "sweep run -q"}) {
      const std::string out = command == "sweep check" ? "" : " --out " + (dir / "out").string();
      const Result r = Capture("cd '" + dir.string() + "' && " + TESTBED_CLI + " " + command + " sweep.yaml" + out);
      EXPECT_EQ(r.code, 2) << c.id << " (" << command << "):\n" << c.text << r.out;
      EXPECT_NE(r.out.find(place), std::string::npos) << c.id << ": wanted " << place << "\n" << c.text << r.out;
      EXPECT_NE(r.out.find(c.message), std::string::npos) << c.id << ": wanted " << c.message << "\n" << r.out;
      EXPECT_EQ(Entries(dir), (std::vector<std::string>{"base.yaml", "sweep.yaml"})) << c.id << " wrote something";
    }
  }
}

// Item 12 of the reliability issue: a base scene that is no scene (here a password file)
// is refused without its text in the message.
TEST(MalformedSweeps, ABaseSceneThatIsNoSceneIsNotQuoted) {
  const fs::path dir = testbed::testing_files::FreshDir("malformed", "base", true);
  std::ofstream(dir / "secret.yaml") << "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin\n";
  std::ofstream(dir / "sweep.yaml") << "name: m\nscene: secret.yaml\n";
  const Result r = Capture(std::string(TESTBED_CLI) + " sweep check " + (dir / "sweep.yaml").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("secret.yaml:1:1: <root>: a scene must be a map of keys"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("root:x"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("daemon"), std::string::npos) << r.out;
}

}  // namespace
