// The schema machinery on a small struct of its own: reading with unknown, unused and
// missing keys reported at their place, variants in the same map and in a child map,
// fields restricted to an enumeration value, the canonical writer, bound checks with
// their keys, declared paths and the documentation tables.
#include "config/schema.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "config/scene_error.h"
#include "config/yaml_document.h"
#include "config/yaml_writer.h"

namespace testbed::config::toy {

enum class Kind { kRound, kSquare };
inline constexpr EnumNames<Kind, 2> kKindNames{"kind", {{{Kind::kRound, "round"}, {Kind::kSquare, "square"}}}};
constexpr const auto& NamesOf(Tag<Kind>) { return kKindNames; }

struct Leaf {
  double size = 1.0;  // m
  int count = 2;
};

struct Apple {
  static constexpr std::string_view kName = "apple";
  double sweetness = 0.5;
};
struct Lemon {
  static constexpr std::string_view kName = "lemon";
  double sourness = 2.0;
  bool peeled = false;
};
using Fruit = std::variant<Apple, Lemon>;

struct Gear {
  static constexpr std::string_view kName = "gear";
  int teeth = 12;
};
struct Belt {
  static constexpr std::string_view kName = "belt";
};
using Drive = std::variant<Gear, Belt>;

struct Toy {
  std::string label;
  Kind kind = Kind::kRound;
  double radius = 0.25;                 // only for round
  Eigen::Vector2d corner = {1.0, 1.0};  // only for square
  Leaf leaf;
  std::vector<Eigen::Vector2d> points;
  std::optional<bool> flag;
  Fruit fruit;  // its keys in this map
  Drive drive;  // its keys under `parts`
};

const MapSchema<Leaf>& SchemaOf(Tag<Leaf>);
const MapSchema<Apple>& SchemaOf(Tag<Apple>);
const MapSchema<Lemon>& SchemaOf(Tag<Lemon>);
const MapSchema<Gear>& SchemaOf(Tag<Gear>);
const MapSchema<Belt>& SchemaOf(Tag<Belt>);
const MapSchema<Toy>& SchemaOf(Tag<Toy>);

const MapSchema<Leaf>& SchemaOf(Tag<Leaf>) {
  static const MapSchema<Leaf> s = MapSchema<Leaf>()
      .Field("size", &Leaf::size, {.unit = "m", .range = kPositive, .doc = "how big"})
      .Field("count", &Leaf::count, {.range = kAtLeastOne});
  return s;
}
const MapSchema<Apple>& SchemaOf(Tag<Apple>) {
  static const MapSchema<Apple> s = MapSchema<Apple>()
      .Field("sweetness", &Apple::sweetness, {.range = {0, false, 1, false}});
  return s;
}
const MapSchema<Lemon>& SchemaOf(Tag<Lemon>) {
  static const MapSchema<Lemon> s = MapSchema<Lemon>()
      .Field("sourness", &Lemon::sourness, {.range = kNonNegative}).Field("peeled", &Lemon::peeled);
  return s;
}
const MapSchema<Gear>& SchemaOf(Tag<Gear>) {
  static const MapSchema<Gear> s = MapSchema<Gear>()
      .Field("teeth", &Gear::teeth, {.range = {6, false, 200, false}});
  return s;
}
const MapSchema<Belt>& SchemaOf(Tag<Belt>) {
  static const MapSchema<Belt> s;
  return s;
}
const MapSchema<Toy>& SchemaOf(Tag<Toy>) {
  static const MapSchema<Toy> s = MapSchema<Toy>()
      .Field("label", &Toy::label, {.doc = "a name", .required = true})
      .Field("kind", &Toy::kind)
      .Field("radius", &Toy::radius, {.unit = "m", .range = kPositive, .when_key = "kind", .when = {"round"}})
      .Field("corner", &Toy::corner, {.unit = "m", .shape = "[x, y]", .when_key = "kind", .when = {"square"}})
      .Field("leaf", &Toy::leaf)
      .Field("points", &Toy::points, {.unit = "m", .shape = "[x, y]", .items = "points"})
      .Field("flag", &Toy::flag)
      .Variant("fruit", &Toy::fruit, {.what = "fruit"})
      .Variant("drive", &Toy::drive, {.what = "drive", .fields_in = "parts"});
  return s;
}

}  // namespace testbed::config::toy

namespace testbed::config {
namespace {

using toy::Toy;

const MapSchema<Toy>& Schema() { return SchemaOf(Tag<Toy>{}); }

Toy Read(const std::string& yaml) {
  const Node root = ParseYamlDocument(yaml, "toy.yaml", "toy", "label");
  Toy t;
  ReadMap(Schema(), root, "", &t);
  return t;
}

// "LINE:COLUMN: KEY: MESSAGE" of the error reading `yaml`, or "" when it reads.
std::string ErrorOf(const std::string& yaml) {
  try {
    Read(yaml);
  } catch (const SceneError& e) {
    return std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.key() + ": " + e.message();
  }
  return "";
}

TEST(Schema, ReadsEveryKindOfFieldAndKeepsDefaults) {
  const Toy t = Read("label: x\nleaf: {count: 3}\npoints: [[1, 2], [3, 4]]\nflag: true\nfruit: lemon\nsourness: 4\n"
                     "drive: gear\nparts: {teeth: 20}\n");
  EXPECT_EQ(t.label, "x");
  EXPECT_EQ(t.kind, toy::Kind::kRound);
  EXPECT_EQ(t.leaf.size, 1.0);  // absent: the default
  EXPECT_EQ(t.leaf.count, 3);
  ASSERT_EQ(t.points.size(), 2u);
  EXPECT_EQ(t.points[1], Eigen::Vector2d(3, 4));
  EXPECT_EQ(t.flag, true);
  ASSERT_TRUE(std::holds_alternative<toy::Lemon>(t.fruit));
  EXPECT_EQ(std::get<toy::Lemon>(t.fruit).sourness, 4.0);
  EXPECT_FALSE(std::get<toy::Lemon>(t.fruit).peeled);
  EXPECT_EQ(std::get<toy::Gear>(t.drive).teeth, 20);
  const Toy d = Read("label: y\n");
  EXPECT_TRUE(std::holds_alternative<toy::Apple>(d.fruit));  // the variant's default alternative
  EXPECT_FALSE(d.flag.has_value());
}

TEST(Schema, KeysAreCheckedBeforeValues) {
  EXPECT_EQ(ErrorOf("label: x\nradus: 1\n"), "2:1: radus: unknown key 'radus' (did you mean 'radius'?)");
  EXPECT_EQ(ErrorOf("label: x\nzzz: 1\nradius: -1\n"),
            "2:1: zzz: unknown key 'zzz'; allowed here: label, kind, radius, leaf, points, flag, fruit, "
            "sweetness, drive, parts");
  EXPECT_EQ(ErrorOf("leaf: {}\n"), "1:1: label: missing required key 'label' in the scene (a name)");
  EXPECT_EQ(ErrorOf("label: x\nleaf: 3\n"), "2:7: leaf: expected a map of keys (size, count), found '3'");
}

TEST(Schema, FieldsOfAnotherEnumerationValueAreErrors) {
  EXPECT_EQ(ErrorOf("label: x\nkind: square\nradius: 1\n"),
            "3:1: radius: 'radius' is not used by kind 'square' (it uses: label, corner, leaf, points, flag, "
            "sweetness, parts)");
  EXPECT_EQ(ErrorOf("label: x\ncorner: [1, 2]\n"), "2:1: corner: 'corner' is not used by kind 'round' (it uses: "
                                                   "label, radius, leaf, points, flag, sweetness, parts)");
  EXPECT_EQ(Read("label: x\nkind: square\ncorner: [2, 3]\n").corner, Eigen::Vector2d(2, 3));
}

TEST(Schema, KeysOfAnotherAlternativeAreErrors) {
  EXPECT_EQ(ErrorOf("label: x\nsourness: 1\n"), "2:1: sourness: 'sourness' is not used by fruit 'apple' (it uses: "
                                                "label, radius, leaf, points, flag, sweetness, parts)");
  EXPECT_EQ(ErrorOf("label: x\nfruit: pear\n"),
            "2:8: fruit: unknown fruit 'pear'; expected one of: apple, lemon");
  EXPECT_EQ(ErrorOf("label: x\ndrive: belt\nparts: {teeth: 3}\n"),
            "3:9: parts.teeth: 'teeth' is not used by drive 'belt' (it uses: nothing)");
  EXPECT_EQ(ErrorOf("label: x\nparts: {teth: 3}\n"), "2:9: parts.teth: unknown key 'teth' (did you mean 'teeth'?)");
}

TEST(Schema, WritesEveryActiveKeyInDeclarationOrder) {
  const Toy t = Read("label: x\nkind: square\nfruit: lemon\npoints: [[1, 2]]\n");
  EXPECT_EQ(WriteYaml(WriteMap(Schema(), t)),
            "label: \"x\"\nkind: square\ncorner: [1, 1]\nleaf:\n  size: 1\n  count: 2\npoints: [[1, 2]]\n"
            "fruit: lemon\nsourness: 2\npeeled: false\ndrive: gear\nparts:\n  teeth: 12\n");
  // Reading the written text gives the same value.
  const std::string again = WriteYaml(WriteMap(Schema(), Read(WriteYaml(WriteMap(Schema(), t)))));
  EXPECT_EQ(again, WriteYaml(WriteMap(Schema(), t)));
}

TEST(Schema, CheckNamesTheKeyOfTheFirstValueOutOfBounds) {
  Toy t;
  EXPECT_FALSE(Schema().Check(t));
  t.leaf.size = 0;
  EXPECT_EQ(Schema().Check(t)->key(), "leaf.size");
  EXPECT_EQ(Schema().Check(t)->message, "must be > 0 m, found 0 m");
  EXPECT_FALSE(Schema().Check(t, false));  // nested maps skipped
  t = {};
  t.drive = toy::Gear{3};
  EXPECT_EQ(Schema().Check(t)->key(), "parts.teeth");
  EXPECT_EQ(Schema().Check(t)->message, "must lie in 6..200, found 3");
  t = {};
  t.radius = -1;
  EXPECT_EQ(Schema().Check(t)->key(), "radius");
  t.kind = toy::Kind::kSquare;  // radius unused then: not checked
  EXPECT_FALSE(Schema().Check(t));
  t = {};
  t.fruit = toy::Apple{1.5};
  EXPECT_EQ(Schema().Check(t)->message, "must be <= 1, found 1.5");
  t = {};
  t.leaf.size = std::nan("");
  EXPECT_EQ(Schema().Check(t)->message, "must be a finite number, found nan");
  EXPECT_EQ(Schema().CheckKey("leaf", t)->key(), "leaf.size");
  EXPECT_FALSE(Schema().CheckKey("radius", t));
}

TEST(Schema, DeclaresPathsOfEveryAlternative) {
  const auto declared = [](const std::string& text) {
    std::string error;
    return Schema().Declares(ParseKeyPath(text, 1, &error), 0);
  };
  for (const char* yes : {"label", "leaf.size", "points[7]", "corner[1]", "sourness", "peeled", "parts.teeth"}) {
    EXPECT_TRUE(declared(yes)) << yes;
  }
  for (const char* no : {"leaf.weight", "corner[2]", "teeth", "parts.sourness", "label.x"}) {
    EXPECT_FALSE(declared(no)) << no;
  }
}

TEST(Schema, DocumentsEveryMapAndAlternative) {
  DocTables tables;
  Schema().Document("", "", &tables);
  std::vector<std::string> names;
  for (const DocTable& t : tables) names.push_back(t.path + (t.variant.empty() ? "" : " (" + t.variant + ")"));
  EXPECT_EQ(names, (std::vector<std::string>{"", "leaf", " (fruit: apple)", " (fruit: lemon)", "parts (drive: gear)",
                                             "parts (drive: belt)"}));
  const DocRow& radius = tables[0].rows[2];
  EXPECT_EQ(radius.key, "radius");
  EXPECT_EQ(radius.type, "number");
  EXPECT_EQ(radius.unit, "m");
  EXPECT_EQ(radius.default_text, "`0.25`");
  EXPECT_EQ(radius.constraints, "> 0; only with `kind` `round`");
  EXPECT_EQ(tables[0].rows[0].default_text, "**required**");
  EXPECT_EQ(tables[0].rows[1].type, "`round` | `square`");
  EXPECT_EQ(tables[0].rows[5].type, "sequence of [x, y]");
  EXPECT_EQ(tables[0].rows[6].default_text, "—");  // an optional without a value
  EXPECT_EQ(tables[1].rows[1].constraints, "≥ 1");
}

}  // namespace
}  // namespace testbed::config
