// The YAML writer: what it writes reads back as the same tree (strings with quotes,
// backslashes and control characters included), in block and flow form.
#include "config/yaml_writer.h"

#include <gtest/gtest.h>

#include "config/yaml_document.h"
#include "tests/config/same_tree.h"

namespace testbed::config {
namespace {

TEST(YamlWriter, WhatItWritesReadsBackTheSame) {
  const std::string text = R"(name: "a \"quoted\" \\ name"
odd: "tab\there, newline\nthere, bell\x07"
n: -1.5e-09
list: [1, 2, [3, 4]]
empty_list: []
empty_map: {}
nested:
  deeper:
    x: 1
items:
  - a: 1
    b: [1, 2]
  - c: {}
  - 7
)";
  const Node root = ParseYamlDocument(text, "w.yaml", "file", "keys");
  const std::string written = WriteYaml(root);
  ExpectSameTree(ParseYamlDocument(written, "again.yaml", "file", "keys"), root);
  EXPECT_EQ(WriteYaml(ParseYamlDocument(written, "again.yaml", "file", "keys")), written);
  EXPECT_NE(written.find("items:\n  - a: 1\n    b: [1, 2]\n  - c: {}\n  - 7\n"), std::string::npos) << written;
  EXPECT_EQ(WriteFlow(root.entries[3].value), "[1, 2, [3, 4]]");
}

}  // namespace
}  // namespace testbed::config
