// Reading a document file: only regular files (or standard input) of bounded size, read
// without blocking on a FIFO or draining a device; errors name the file at 1:1.
#include "config/yaml_document.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/scene_error.h"
#include "tests/test_files.h"

namespace testbed::config {
namespace {

namespace fs = std::filesystem;

// The message ReadDocumentFile throws for `path`, or "" when it reads it.
std::string ReadError(const std::string& path) {
  try {
    ReadDocumentFile(path, "scene");
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 1);
    EXPECT_EQ(e.key(), "<file>");
    return e.message();
  }
  return "";
}

TEST(ReadDocumentFile, ReadsARegularFile) {
  const fs::path dir = testing_files::FreshDir("doc", "regular", true);
  std::ofstream(dir / "s.yaml") << "name: x\n";
  EXPECT_EQ(ReadDocumentFile((dir / "s.yaml").string(), "scene"), "name: x\n");
}

TEST(ReadDocumentFile, RejectsWhatIsNotARegularFile) {
  const fs::path dir = testing_files::FreshDir("doc", "special", true);
  EXPECT_NE(ReadError((dir / "missing.yaml").string()).find("no such file"), std::string::npos);
  EXPECT_NE(ReadError(dir.string()).find("is a directory, expected a YAML scene file"), std::string::npos);
  EXPECT_NE(ReadError("/dev/null").find("is not a regular file"), std::string::npos);
  EXPECT_NE(ReadError("/dev/zero").find("is not a regular file"), std::string::npos);
  // A FIFO without a writer: refused at once instead of blocking for ever.
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(ReadError(fifo.string()).find("is not a regular file"), std::string::npos);
}

TEST(ReadDocumentFile, RejectsAFileOverTheLimitWithoutReadingIt) {
  const fs::path dir = testing_files::FreshDir("doc", "huge", true);
  const fs::path big = dir / "big.yaml";
  std::ofstream(big) << "name: x\n";
  fs::resize_file(big, kMaxDocumentBytes + 1);  // sparse: nothing is written
  const std::string message = ReadError(big.string());
  EXPECT_NE(message.find("may hold at most 16 MiB"), std::string::npos) << message;
}

TEST(ParseYamlDocument, RefusesTextOverTheLimit) {
  const std::string text = "name: " + std::string(kMaxDocumentBytes, 'x') + "\n";
  try {
    ParseYamlDocument(text, "big.yaml", "scene", "name");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(e.message().find("at most 16 MiB"), std::string::npos) << e.message();
  }
}

TEST(ParseYamlDocument, SequencesOfSequencesOnOneLineCount) {
  std::string deep = "a:\n";
  for (int i = 0; i < 80; ++i) deep += "- ";
  deep += "x\n";
  EXPECT_THROW(ParseYamlDocument(deep, "d.yaml", "scene", "name"), SceneError);
  // Brackets inside quotes and comments are text.
  const std::string quoted = "a: '" + std::string(100, '[') + "' # " + std::string(100, '{') + "\n";
  EXPECT_NO_THROW(ParseYamlDocument(quoted, "q.yaml", "scene", "name"));
}

}  // namespace
}  // namespace testbed::config

namespace testbed::config {
namespace {

TEST(ParseYamlDocument, AQuoteInsideAPlainValueOpensNothing) {
  EXPECT_NO_THROW(ParseYamlDocument("description: it's the robot's \"goal\n", "p.yaml", "scene", "name"));
  EXPECT_NO_THROW(ParseYamlDocument("a: 'multi\n  line'\nb: [\"x\", 'y''s']\n", "p.yaml", "scene", "name"));
}

// The text of `key` in `yaml`, which must parse.
std::string ScalarOf(const std::string& yaml, const std::string& key) {
  const Node root = ParseYamlDocument(yaml, "b.yaml", "scene", "name");
  const Node* value = root.Find(key);
  return value != nullptr ? value->text : "<no " + key + ">";
}

TEST(ParseYamlDocument, ABlockScalarsLinesStartingWithAQuoteAreText) {
  for (const std::string header : {"|", ">", "|-", ">+", "|2", ">-2", "| # a comment"}) {
    for (const std::string quote : {"'", "\""}) {
      const std::string yaml = "description: " + header + "\n  " + quote + "quoted at start of a line\n  it's fine\n" +
                               "\n  " + quote + "again\nname: x\n";
      EXPECT_NE(ScalarOf(yaml, "description").find(quote + "quoted at start of a line"), std::string::npos) << yaml;
      EXPECT_EQ(ScalarOf(yaml, "name"), "x") << yaml;
    }
  }
  // In a sequence, nested below a key, and brackets in the text count no nesting.
  EXPECT_EQ(ScalarOf("a:\n  - >\n    'x\n  - b\nname: x\n", "name"), "x");
  EXPECT_EQ(ScalarOf("a:\n  - k: |\n      \"x\nname: x\n", "name"), "x");
  EXPECT_EQ(ScalarOf("description: |\n  " + std::string(100, '[') + "\nname: x\n", "name"), "x");
}

TEST(ParseYamlDocument, AQuoteLeftOpenAfterABlockScalarIsStillFound) {
  // The block ends at the first line not indented past its key: the quote there opens.
  for (const std::string yaml : {"description: |\n  text\nname: 'x\n", "a:\n  k: >-\n    text\n  b: \"x\n",
                                 "- |\n  text\n- 'x\n", "description: |x 'y\nname: 'x\n"}) {
    try {
      ParseYamlDocument(yaml, "b.yaml", "scene", "name");
      ADD_FAILURE() << "accepted:\n" << yaml;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.message(), "YAML syntax error: the quoted value that starts here is never closed") << yaml;
    }
  }
}

}  // namespace
}  // namespace testbed::config
