// The scene's schema: docs/scene-format.md holds every table generated from it, every key
// the canonical scene writes is documented, every number has a unit or is a listed
// dimensionless one, and the key paths `--unset` accepts are the declared ones.
#include "scene/scene_schema.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "config/schema_docs.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"
#include "tests/test_files.h"

namespace testbed::scene {
namespace {

const config::MapSchema<Scene>& TheSchema() { return SchemaOf(config::Tag<Scene>{}); }

config::DocTables Tables() {
  config::DocTables tables;
  TheSchema().Document("", "", &tables);
  return tables;
}

TEST(SceneSchema, DocsPageHoldsEveryGeneratedTable) {
  const std::string page =
      testing_files::Slurp(std::filesystem::path(TESTBED_SOURCE_DIR) / "docs" / "scene-format.md");
  ASSERT_FALSE(page.empty());
  for (const config::DocTable& t : Tables()) {
    const std::string block = config::DocMarker(t) + "\n" + config::MarkdownTable(t) + config::kDocEndMarker;
    EXPECT_NE(page.find(block), std::string::npos)
        << "docs/scene-format.md does not hold the schema's table of " << config::DocMarker(t)
        << " as declared; run tools/update_scene_docs.sh. Expected:\n" << block;
  }
}

// Every key a scene can have appears as a row of some table.
TEST(SceneSchema, EveryKeyOfTheCanonicalSceneIsDocumented) {
  std::set<std::string> documented;
  for (const config::DocTable& t : Tables()) {
    for (const config::DocRow& r : t.rows) documented.insert(r.key);
  }
  const Scene s = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/fixed-near-goal-rostami2018.yaml");
  std::string text = CanonicalSceneYaml(s);
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    std::string line = text.substr(at, end - at);
    at = end + 1;
    line.erase(0, line.find_first_not_of(" -"));
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    EXPECT_TRUE(documented.count(line.substr(0, colon))) << line;
  }
}

// A row's name in the messages below: "controller.apf.w (cost: ppf)".
std::string RowName(const config::DocTable& t, const config::DocRow& r) {
  return (t.path.empty() ? "" : t.path + ".") + r.key + (t.variant.empty() ? "" : " (" + t.variant + ")");
}

// A number, an integer, a vector of numbers ("[x, y]", "3 numbers") or a sequence of them.
bool IsNumeric(const std::string& type) {
  const std::string t = type.starts_with("sequence of ") ? type.substr(12) : type;
  return t == "number" || t == "integer" || t.starts_with("[") || t.ends_with(" numbers");
}

bool IsNonNumeric(const std::string& type) {
  return type == "string" || type == "boolean" || type == "map" || type == "map or scalar" ||
         type == "sequence of maps" || type.starts_with("`") || type.starts_with("sequence of `");
}

// The numbers whose unit is left empty ("—" in the tables): dimensionless (config/field_info.h).
// A new number needs a unit, or a place here.
const std::set<std::string> kDimensionless = {
    "seed",                                       // a seed, not a quantity
    "dynamics.ground_friction",                   // friction coefficient
    "dynamics.wheel_friction",                    // friction coefficient
    "dynamics.solver_iterations",                 // count
    "controller.alpha (type: sdre)",              // SDC weights
    "controller.apf.w (cost: ppf)",               // weight
    "controller.apf.s (cost: ppf)",               // coefficient
    "controller.apf.w (cost: mohammadi2016)",     // weight
    "controller.apf.m (cost: rostami2018)",       // gain
    "controller.apf.z (cost: rostami2018)",       // exponent
    "controller.riccati.residual_tolerance",      // relative residual
    "controller.riccati.stability_margin",        // relative margin
    "controller.riccati.max_newton_iterations",   // count
    "controller.riccati.max_sign_iterations",     // count
    "sensing.obstacles.dropout",                  // probability
    "output.render.every",                        // count
    "expect.max_riccati_failures",                // count
};

TEST(SceneSchema, EveryNumberHasAUnitOrIsListedDimensionless) {
  std::set<std::string> unitless;
  for (const config::DocTable& t : Tables()) {
    for (const config::DocRow& r : t.rows) {
      const std::string name = RowName(t, r);
      ASSERT_NE(IsNumeric(r.type), IsNonNumeric(r.type))
          << name << ": a type this test does not know, " << r.type;
      if (!IsNumeric(r.type)) continue;
      if (r.unit.empty()) {
        unitless.insert(name);
        EXPECT_TRUE(kDimensionless.count(name))
            << name << " (" << r.type << ") has no unit: give its schema entry a .unit, or list it "
            << "here if it is dimensionless";
      }
    }
  }
  for (const std::string& name : kDimensionless) {
    EXPECT_TRUE(unitless.count(name)) << name << " is listed as dimensionless but is no unit-less number";
  }
}

TEST(SceneSchema, DeclaresTheKeyPathsOfEveryVariant) {
  const auto declared = [](const std::string& text) {
    std::string error;
    const config::KeyPath path = config::ParseKeyPath(text, 1, &error);
    EXPECT_TRUE(error.empty()) << error;
    return TheSchema().Declares(path, 0);
  };
  for (const char* yes : {"duration", "robot.body.length", "controller.apf", "controller.apf.w",
                          "controller.apf.offset", "controller.working_point.phi", "controller.Q[4]",
                          "obstacles[3]", "obstacles[0].motion.velocity", "obstacles[2].motion.waypoints[1]",
                          "output.render.eye"}) {
    EXPECT_TRUE(declared(yes)) << yes;
  }
  for (const char* no : {"durations", "robot.body.mass", "controller.apf.q", "controller.Q[5]",
                         "obstacles.motion", "obstacles[0].motion.speeed", "duration.x"}) {
    EXPECT_FALSE(declared(no)) << no;
  }
}

}  // namespace
}  // namespace testbed::scene
