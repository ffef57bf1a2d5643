// The sweep file's declared keys: docs/sweep-format.md holds every table generated from
// them, and the loader reads exactly them (a key of neither the settings nor the
// sections is an error).
#include "sweep/sweep_settings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "config/schema.h"
#include "config/schema_docs.h"
#include "tests/test_files.h"

namespace testbed::sweep {
namespace {

TEST(SweepSettings, DocsPageHoldsEveryGeneratedTable) {
  const std::string page =
      testing_files::Slurp(std::filesystem::path(TESTBED_SOURCE_DIR) / "docs" / "sweep-format.md");
  ASSERT_FALSE(page.empty());
  const config::DocTables tables = SweepDocTables();
  ASSERT_EQ(tables.size(), 2u);
  for (const config::DocTable& t : tables) {
    const std::string block = config::DocMarker(t) + "\n" + config::MarkdownTable(t) + config::kDocEndMarker;
    EXPECT_NE(page.find(block), std::string::npos)
        << "docs/sweep-format.md does not hold the table of " << config::DocMarker(t)
        << " as declared; run tools/update_scene_docs.sh. Expected:\n" << block;
  }
}

TEST(SweepSettings, SectionsAndSettingsDoNotShareAKey) {
  const std::vector<std::string> settings = SchemaOf(config::Tag<SweepSettings>{}).AllKeys();
  for (const std::string& section : SweepSectionKeys()) {
    EXPECT_EQ(std::count(settings.begin(), settings.end(), section), 0) << section;
    const std::string page =
        testing_files::Slurp(std::filesystem::path(TESTBED_SOURCE_DIR) / "docs" / "sweep-format.md");
    EXPECT_NE(page.find("| `" + section + "` |"), std::string::npos) << section << " is not documented";
  }
}

}  // namespace
}  // namespace testbed::sweep
