#include "sweep/random_value.h"

#include <gtest/gtest.h>

#include <map>

#include "config/scene_error.h"
#include "config/yaml_document.h"

namespace testbed::sweep {
namespace {

config::Node Yaml(const std::string& text) {
  return config::ParseYamlDocument("v: " + text + "\n", "f.yaml", "test", "v").entries[0].value;
}

RandomValue Parse(const std::string& text) { return RandomValue::Parse(Yaml(text), "random.k"); }

std::string ParseError(const std::string& text) {
  try {
    Parse(text);
  } catch (const config::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(RandomValue, PlainValuesDrawThemselves) {
  const RandomValue v = Parse("{a: 1, b: [2, 3]}");
  EXPECT_FALSE(v.random());
  EXPECT_TRUE(v.Columns("k").empty());
  math::CounterRng rng(1, 0);
  const config::Node n = v.Draw(&rng, "k", [](const std::string&, std::string) { FAIL(); });
  ASSERT_TRUE(n.IsMap());
  EXPECT_EQ(n.Find("a")->text, "1");
  EXPECT_EQ(rng.draws(), 0u);
}

TEST(RandomValue, DrawsWithinBoundsAndReportsExactCells) {
  const RandomValue v = Parse("{x: {uniform: [1, 2]}, n: {integer: [3, 5]}, g: {normal: {mean: 0, std: 10, clip: [-1, 1]}}}");
  ASSERT_TRUE(v.random());
  EXPECT_EQ(v.Columns("k"), (std::vector<std::string>{"k.x", "k.n", "k.g"}));
  for (std::uint64_t s = 0; s < 200; ++s) {
    math::CounterRng rng(9, s);
    std::map<std::string, std::string> cells;
    const config::Node n = v.Draw(&rng, "k", [&cells](const std::string& c, std::string t) { cells[c] = t; });
    const double x = std::stod(n.Find("x")->text), g = std::stod(n.Find("g")->text);
    const long k = std::stol(n.Find("n")->text);
    EXPECT_GE(x, 1.0);
    EXPECT_LT(x, 2.0);
    EXPECT_GE(k, 3);
    EXPECT_LE(k, 5);
    EXPECT_GE(g, -1.0);
    EXPECT_LE(g, 1.0);
    EXPECT_EQ(cells["k.x"], n.Find("x")->text);  // the cell reads back as the value set
    EXPECT_EQ(std::stod(cells["k.x"]), x);
  }
}

TEST(RandomValue, SameStreamSameDraw) {
  const RandomValue v = Parse("{choice: {slow: {v: {uniform: [0, 1]}}, fast: {v: {uniform: [5, 6]}}}}");
  const auto draw = [&v](std::uint64_t stream) {
    math::CounterRng rng(4, stream);
    std::string cells;
    const config::Node n = v.Draw(&rng, "k", [&cells](const std::string& c, std::string t) { cells += c + "=" + t + ";"; });
    return cells;
  };
  EXPECT_EQ(draw(3), draw(3));
  EXPECT_NE(draw(3), draw(4));
  EXPECT_EQ(v.Columns("k"), (std::vector<std::string>{"k", "k.v"}));
}

TEST(RandomValue, RepeatsAnItemARandomNumberOfTimes) {
  const RandomValue v = Parse("{repeat: {count: {integer: [1, 3]}, item: {r: {uniform: [0, 1]}, kind: fixed}}}");
  EXPECT_EQ(v.MaxCount(), 3);
  EXPECT_EQ(v.Columns("obstacles"),
            (std::vector<std::string>{"obstacles.count", "obstacles[0].r", "obstacles[1].r", "obstacles[2].r"}));
  std::map<size_t, int> lengths;
  for (std::uint64_t s = 0; s < 300; ++s) {
    math::CounterRng rng(2, s);
    std::map<std::string, std::string> cells;
    const config::Node n = v.Draw(&rng, "obstacles", [&cells](const std::string& c, std::string t) { cells[c] = t; });
    ASSERT_TRUE(n.IsSequence());
    ++lengths[n.items.size()];
    EXPECT_EQ(cells["obstacles.count"], std::to_string(n.items.size()));
    EXPECT_EQ(cells.count("obstacles[" + std::to_string(n.items.size()) + "].r"), 0u);  // absent: empty cell
    EXPECT_EQ(n.items[0].Find("kind")->text, "fixed");
  }
  EXPECT_EQ(lengths.size(), 3u);
}

TEST(RandomValue, ImpossibleParametersAreErrorsAtTheirPlace) {
  EXPECT_EQ(ParseError("{uniform: [2, 1]}"), "f.yaml:1:14: random.k.uniform: low 2 is above high 1");
  EXPECT_EQ(ParseError("{normal: {mean: 0, std: -1}}"),
            "f.yaml:1:28: random.k.normal.std: a standard deviation cannot be negative");
  EXPECT_EQ(ParseError("{integer: [5, 4]}"), "f.yaml:1:14: random.k.integer: low 5 is above high 4");
  EXPECT_EQ(ParseError("{choice: []}"), "f.yaml:1:13: random.k.choice: a choice needs at least one option");
  EXPECT_NE(ParseError("{normal: {mean: 0, sd: 1}}").find("needs 'mean' and 'std'"), std::string::npos);
  EXPECT_NE(ParseError("{repeat: {count: -1, item: 1}}").find("a count must lie in [0, 10000]"), std::string::npos);
  EXPECT_NE(ParseError("{uniform: [0, .inf]}").find("random.k.uniform[1]"), std::string::npos);
}

}  // namespace
}  // namespace testbed::sweep
