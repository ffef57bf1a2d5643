// The tree built from parser events: aliases are copies of what their anchor names (an alias
// inside its own value and an expansion past kMaxDocumentValues are refused at the alias),
// empty values take their key's place, and repeated or non-scalar keys are reported after
// any syntax error, in document order, however large the map.
#include "config/yaml_tree_builder.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "config/scene_error.h"
#include "config/yaml_document.h"
#include "tests/config/same_tree.h"

namespace testbed::config {
namespace {

Node Parse(const std::string& text) { return ParseYamlDocument(text, "t.yaml", "scene", "name"); }

// The error ParseYamlDocument throws for `text` (fails the test when it throws none).
SceneError ParseError(const std::string& text) {
  try {
    Parse(text);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return SceneError("none", 0, 0, "", "");
}

TEST(YamlTreeBuilder, AnAliasIsACopyOfWhatItsAnchorNames) {
  const Node root = Parse("a: &x {b: 1, c: [2, '3']}\nd: *x\ne: [*x, &y 4, *y]\n");
  ExpectSameTree(*root.Find("d"), *root.Find("a"));
  ExpectSameTree(root.Find("e")->items[0], *root.Find("a"));
  EXPECT_EQ(root.Find("e")->items[2].text, "4");
  // A copy is placed where its anchor's value was written (line 1, column 4).
  EXPECT_EQ(root.Find("d")->source.line, 1);
  EXPECT_EQ(root.Find("d")->source.column, 4);
  EXPECT_TRUE(root.Find("d")->Find("c")->items[1].quoted);
}

TEST(YamlTreeBuilder, AnAliasOfAnEmptyValueTakesItsOwnKeysPlace) {
  const Node root = Parse("a: &n\nb: *n\n");
  EXPECT_TRUE(root.Find("b")->IsNull());
  EXPECT_EQ(root.Find("b")->source.line, 2);
  EXPECT_EQ(root.Find("b")->source.column, 1);
}

TEST(YamlTreeBuilder, AnAnchoredKeyAndARedefinedAnchorResolve) {
  const Node root = Parse("&k a: 1\nb: *k\nc: &v 1\nd: &v 2\ne: *v\n");
  EXPECT_EQ(root.Find("b")->text, "a");
  EXPECT_EQ(root.Find("e")->text, "2");  // the latest definition
}

TEST(YamlTreeBuilder, AnAliasInsideTheValueItNamesIsRefusedAtTheAlias) {
  const SceneError in_sequence = ParseError("name: t\na: &c [1, *c]\n");
  EXPECT_EQ(in_sequence.line(), 2);
  EXPECT_EQ(in_sequence.column(), 11);
  EXPECT_EQ(in_sequence.key(), "a[1]");
  EXPECT_NE(in_sequence.message().find("the alias *c lies inside the value that its anchor &c names"),
            std::string::npos)
      << in_sequence.message();
  const SceneError in_map = ParseError("name: t\nm: &m\n  b: {c: *m}\n");
  EXPECT_EQ(in_map.line(), 3);
  EXPECT_EQ(in_map.key(), "m.b.c");
}

TEST(YamlTreeBuilder, AnExpansionPastTheLimitIsRefusedWhereItCrossesIt) {
  // Ten aliases of ten aliases of ...: 10^7 values from a few hundred bytes.
  std::string text = "name: t\nl0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i <= 7; ++i) {
    text += "l" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  const SceneError e = ParseError(text);
  EXPECT_NE(e.message().find("more than " + std::to_string(kMaxDocumentValues) + " values"), std::string::npos)
      << e.message();
  EXPECT_EQ(e.key().substr(0, 3), "l5[");  // l5 alone holds 1,111,111
}

TEST(YamlTreeBuilder, ARepeatedKeyIsFoundInALargeMap) {
  std::string text = "name: t\n";
  for (int i = 0; i < 40; ++i) text += "k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  text += "k5: again\n";
  const SceneError e = ParseError(text);
  EXPECT_EQ(e.line(), 42);
  EXPECT_EQ(e.key(), "k5");
  EXPECT_NE(e.message().find("duplicate key 'k5' (first given at line 7)"), std::string::npos) << e.message();
}

TEST(YamlTreeBuilder, KeyErrorsComeAfterSyntaxErrorsAndInDocumentOrder) {
  EXPECT_NE(ParseError("name: t\n? [1]\n: 2\nb: [\n").message().find("YAML syntax error"), std::string::npos);
  // The first problem in the text is the one reported: a non-scalar key before a repeat.
  const SceneError first = ParseError("name: t\n? {a: 1, a: 2}\n: 3\nname: u\n");
  EXPECT_EQ(first.line(), 2);
  EXPECT_NE(first.message().find("map keys must be plain names, found a map"), std::string::npos)
      << first.message();
}

TEST(YamlTreeBuilder, OptionValuesResolveAliasesAndCountColumns) {
  const auto option = std::make_shared<const std::string>("--set a=[&x 1, *x]");
  const Node value = ParseOptionValue("[&x 1, *x]", option, 9, "a");
  ASSERT_EQ(value.items.size(), 2u);
  EXPECT_EQ(value.items[1].text, "1");
  EXPECT_EQ(value.items[1].source.column, 10);  // where the anchored 1 was written
  try {
    ParseOptionValue("&x [*x]", option, 9, "a");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "a[0]");
    EXPECT_TRUE(e.from_option());
  }
}

}  // namespace
}  // namespace testbed::config
