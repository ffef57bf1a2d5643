#include "sweep/sweep_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "config/config_issue.h"
#include "config/overrides.h"
#include "config/range.h"
#include "config/scalars.h"
#include "config/schema.h"
#include "config/yaml_document.h"
#include "engine/canonical_scene.h"
#include "engine/scene_loader.h"
#include "engine/scene_validation.h"

namespace testbed::sweep {
namespace {

using config::Fail;
using config::Node;

constexpr std::int64_t kMaxRuns = std::int64_t{1} << 31;

// A scene key path written as a key of the sweep file, checked against the scene schema.
config::KeyPath SceneKey(const Node::Entry& e, const std::string& section) {
  std::string error;
  const config::KeyPath path = config::ParseKeyPath(e.key, e.key_source.column, &error);
  const std::string where = config::ChildKey(section, e.key);
  if (path.empty()) Fail(e.key_source, where, "bad scene key '" + e.key + "': " + error);
  const std::string problem = config::UndeclaredKeyMessage(path, engine::SceneOverrideSchema());
  if (!problem.empty()) Fail(e.key_source, where, problem);
  if (path[0].key == "name") Fail(e.key_source, where, "a sweep names its runs itself (<sweep name>-<index>)");
  if (path[0].key == "seed") {
    Fail(e.key_source, where,
         "a sweep seeds its runs itself, from its own seed and the run's sample (change the sweep's seed, or use "
         "samples for more noise realisations)");
  }
  return path;
}

const Node& MapOf(const Node& n, const std::string& key, std::string_view what) {
  if (!n.IsMap()) Fail(n, key, "expected " + std::string(what) + ", found " + n.Describe());
  return n;
}

std::vector<Assignment> Assignments(const Node& map, const std::string& section) {
  std::vector<Assignment> out;
  for (const Node::Entry& e : MapOf(map, section, "a map of scene keys to values").entries) {
    out.push_back({e.key, SceneKey(e, section), e.key_source, e.value});
  }
  return out;
}

std::string CellText(const Node& value) { return value.IsScalar() ? value.text : config::FlowText(value); }

// [from, to, count] of linspace / logspace.
std::vector<double> Spaced(const Node& spec, const std::string& key, bool logarithmic) {
  if (!spec.IsSequence() || spec.items.size() != 3) Fail(spec, key, "expected [from, to, count], found " + spec.Describe());
  const double from = config::ReadNumber(spec.items[0], config::IndexKey(key, 0), "");
  const double to = config::ReadNumber(spec.items[1], config::IndexKey(key, 1), "");
  const long count = config::ReadInteger(spec.items[2], config::IndexKey(key, 2));
  if (count < 1 || count > 1000000) Fail(spec.items[2], config::IndexKey(key, 2), "count must lie in [1, 1000000]");
  if (logarithmic && !(from > 0 && to > 0)) Fail(spec, key, "logspace needs from > 0 and to > 0");
  std::vector<double> values;
  for (long k = 0; k < count; ++k) {
    const double f = count == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(count - 1);
    double v = logarithmic ? std::pow(10.0, std::log10(from) + (std::log10(to) - std::log10(from)) * f)
                           : from + (to - from) * f;
    if (k == count - 1 && count > 1) v = to;  // the end point exactly
    if (k == 0) v = from;
    values.push_back(v);
  }
  return values;
}

Axis ReadAxis(const Node::Entry& e, const std::string& section, bool allow_spacing) {
  const std::string key = config::ChildKey(section, e.key);
  Axis axis{e.key, SceneKey(e, section), e.key_source, {}, {}};
  const Node& v = e.value;
  if (allow_spacing && v.IsMap() && v.entries.size() == 1 &&
      (v.entries[0].key == "linspace" || v.entries[0].key == "logspace")) {
    const bool log = v.entries[0].key == "logspace";
    for (double x : Spaced(v.entries[0].value, config::ChildKey(key, v.entries[0].key), log)) {
      axis.values.push_back(Node::Scalar(config::FormatNumber(x), false, v.entries[0].value.source));
    }
  } else if (v.IsSequence() && !v.items.empty()) {
    axis.values = v.items;
  } else {
    Fail(v, key, std::string("expected a non-empty list of values") +
                     (allow_spacing ? ", {linspace: [from, to, count]} or {logspace: [from, to, count]}" : "") +
                     ", found " + v.Describe());
  }
  for (const Node& value : axis.values) axis.texts.push_back(CellText(value));
  return axis;
}

std::vector<Axis> Axes(const Node& map, const std::string& section, bool allow_spacing) {
  std::vector<Axis> out;
  for (const Node::Entry& e : MapOf(map, section, "a map of scene keys to values").entries) {
    out.push_back(ReadAxis(e, section, allow_spacing));
  }
  return out;
}

// A sweep's or a method's name: a name as a scene's (engine::ValidateSceneName: it names
// files and columns), of at most 64 bytes so that a run's `<name>-<index>` is one too.
constexpr size_t kMaxSweepNameBytes = 64;
void CheckName(const std::string& name, const config::Source& at, const std::string& key) {
  if (const config::MaybeIssue issue = engine::ValidateSceneName(name, key)) Fail(at, key, issue->message);
  if (name.size() > kMaxSweepNameBytes) {
    Fail(at, key, "name is " + std::to_string(name.size()) + " bytes long; at most " +
                      std::to_string(kMaxSweepNameBytes) + " (its runs are named <name>-<index>)");
  }
}

std::vector<Method> Methods(const Node& map) {
  std::vector<Method> out;
  for (const Node::Entry& e : MapOf(map, "methods", "a map of method names to the scene keys they set").entries) {
    CheckName(e.key, e.key_source, config::ChildKey("methods", e.key));
    out.push_back({e.key, e.key_source, Assignments(e.value, config::ChildKey("methods", e.key))});
  }
  if (out.empty()) Fail(map, "methods", "name at least one method (or leave 'methods' out)");
  return out;
}

std::vector<RandomKey> RandomKeys(const Node& map) {
  std::vector<RandomKey> out;
  for (const Node::Entry& e : MapOf(map, "random", "a map of scene keys to distributions").entries) {
    const std::string key = config::ChildKey("random", e.key);
    RandomKey r{e.key, SceneKey(e, "random"), e.key_source, RandomValue::Parse(e.value, key)};
    if (!r.value.random()) Fail(e.value, key, "draws nothing (a fixed value belongs under 'set')");
    out.push_back(std::move(r));
  }
  return out;
}

// The node a schema issue names below `map` (its first key), else the map.
const Node& At(const Node& map, const std::string& key) {
  const Node* n = map.IsMap() ? map.Find(key.substr(0, key.find_first_of(".["))) : nullptr;
  return n ? *n : map;
}

// Reads a map through its schema and checks its bounds; problems at their nodes.
template <class T>
T ReadChecked(const Node& map, const std::string& path) {
  const config::MapSchema<T>& schema = SchemaOf(config::Tag<T>{});
  T value{};
  config::ReadMap(schema, map, path, &value);
  if (const config::MaybeIssue issue = schema.Check(value)) {
    Fail(At(map, issue->key()), config::ChildKey(path, issue->key()), issue->message);
  }
  return value;
}

// Every top-level key: the settings' and the sections'.
std::vector<std::string> TopKeys() {
  std::vector<std::string> keys = SchemaOf(config::Tag<SweepSettings>{}).AllKeys();
  keys.insert(keys.end(), SweepSectionKeys().begin(), SweepSectionKeys().end());
  return keys;
}

// Whether key path `a` is `b` or lies inside it, or the other way round.
bool Overlaps(const std::string& a, const std::string& b) {
  const auto inside = [](const std::string& x, const std::string& y) {
    return x.size() >= y.size() && x.compare(0, y.size(), y) == 0 &&
           (x.size() == y.size() || x[y.size()] == '.' || x[y.size()] == '[');
  };
  return inside(a, b) || inside(b, a);
}

// No key may be varied by two of grid, groups and random, nor lie inside another varied
// key (which value wins would be hidden, and two columns would share a name).
void CheckDistinctKeys(const SweepDefinition& s) {
  std::vector<std::pair<std::string, std::string>> seen;  // key, section
  const auto add = [&seen](const std::string& key, const config::Source& place, const std::string& section) {
    for (const auto& [other, other_section] : seen) {
      if (Overlaps(key, other)) {
        Fail(place, config::ChildKey(section, key),
             "'" + key + "' overlaps '" + other + "' of " + other_section +
                 ": a key may be varied once (by grid, groups or random), and not inside another varied key");
      }
    }
    seen.emplace_back(key, section);
  };
  for (const Axis& a : s.groups) add(a.key, a.place, "groups");
  for (const Axis& a : s.grid) add(a.key, a.place, "grid");
  for (const RandomKey& r : s.random) add(r.key, r.place, "random");
}

std::string ResolveScene(const Node& n, const std::string& given, const std::string& file_label) {
  if (given.empty()) Fail(n, "scene", "name the base scene file");
  const std::filesystem::path p(given);
  if (p.is_absolute() || file_label.empty() || file_label == "<stdin>") return given;
  return (std::filesystem::path(file_label).parent_path() / p).lexically_normal().string();
}

std::string DefaultRead(const std::string& path) { return config::ReadDocumentFile(path, "scene"); }

// "grid point 3 (controller.alpha=[0.5, 0.5, 0.5]), method ppf"
std::string Describe(const SweepDefinition& s, std::int64_t run) {
  const RunCoordinates at = CoordinatesOf(s, run);
  std::string text = "run " + std::to_string(run) + " (method " + s.methods[at.method].name;
  for (size_t k = 0; k < s.groups.size(); ++k) text += ", " + s.groups[k].key + "=" + s.groups[k].texts[at.group_index[k]];
  if (!s.grid.empty()) {
    text += ", grid point " + std::to_string(at.grid_point) + ":";
    for (size_t k = 0; k < s.grid.size(); ++k) text += " " + s.grid[k].key + "=" + s.grid[k].texts[at.grid_index[k]];
  }
  if (s.sampled()) text += ", sample " + std::to_string(at.sample);
  return text + ")";
}

// The sweep entry to blame for an invalid run: the one varying the key the scene error
// names, else the base scene entry.
std::pair<config::Source, std::string> Culprit(const SweepDefinition& s, std::int64_t run, const std::string& key,
                                               const config::Source& scene_place) {
  const RunCoordinates at = CoordinatesOf(s, run);
  for (size_t k = 0; k < s.grid.size(); ++k) {
    if (Overlaps(key, s.grid[k].key)) return {s.grid[k].values[at.grid_index[k]].source, "grid." + s.grid[k].key};
  }
  for (size_t k = 0; k < s.groups.size(); ++k) {
    if (Overlaps(key, s.groups[k].key)) return {s.groups[k].values[at.group_index[k]].source, "groups." + s.groups[k].key};
  }
  for (const RandomKey& r : s.random) {
    if (Overlaps(key, r.key)) return {r.place, "random." + r.key};
  }
  const Method& m = s.methods[at.method];
  for (const Assignment& a : m.sets) {
    if (Overlaps(key, a.key)) return {a.place, "methods." + m.name + "." + a.key};
  }
  return {scene_place, "scene"};
}

void CheckRun(const SweepDefinition& s, std::int64_t run, const config::Source& scene_place) {
  try {
    Materialize(s, run);
  } catch (const config::SceneError& e) {
    const auto [place, key] = Culprit(s, run, e.key(), scene_place);
    throw config::SceneError(place, key, Describe(s, run) + " is not a valid scene: " + e.what());
  } catch (const RejectedDraws& e) {
    throw config::SceneError(s.reject_place, "reject", e.what());
  } catch (const std::invalid_argument& e) {
    throw config::SceneError(scene_place, "scene", Describe(s, run) + " is not a valid scene: " + e.what());
  }
}

}  // namespace

void CheckRuns(const SweepDefinition& s) {
  const config::Source& scene_place = s.base_document.source;
  const std::int64_t per_sample = s.GroupCombos() * static_cast<std::int64_t>(s.methods.size());
  for (std::int64_t g = 0; g < s.GridPoints(); ++g) {
    for (std::int64_t k = 0; k < per_sample; ++k) CheckRun(s, g * s.samples * per_sample + k, scene_place);
  }
  for (std::int64_t sample = 1; sample < s.samples; ++sample) CheckRun(s, sample * per_sample, scene_place);
}

SweepDefinition ParseSweep(const std::string& text, const std::string& file_label, const ReadFile& read) {
  const Node root = config::ParseYamlDocument(text, file_label, "sweep", "name, scene and what varies");
  SweepDefinition s;
  s.file = file_label;
  s.sweep_hash = engine::Fnv1a64Hex(text);
  const std::vector<std::string> top_keys = TopKeys();
  for (const Node::Entry& e : root.entries) {
    if (std::find(top_keys.begin(), top_keys.end(), e.key) == top_keys.end()) {
      Fail(e.key_source, e.key, "unknown key '" + e.key + "'" + config::DidYouMean(e.key, top_keys) +
                                    " (a sweep has " + config::Join(top_keys) + ")");
    }
  }
  Node fixed_keys = Node::Map(root.source);
  for (const Node::Entry& e : root.entries) {
    const auto& sections = SweepSectionKeys();
    if (std::find(sections.begin(), sections.end(), e.key) == sections.end()) fixed_keys.entries.push_back(e);
  }
  for (const char* key : {"name", "scene"}) {
    if (!root.Find(key)) {
      Fail(root, key, std::string("missing required key '") + key + "' in the sweep (a sweep needs a name and a base scene)");
    }
  }
  const SweepSettings settings = ReadChecked<SweepSettings>(fixed_keys, "");
  s.name = settings.name;
  CheckName(s.name, root.Find("name")->source, "name");
  s.description = settings.description;
  s.seed = static_cast<std::uint64_t>(settings.seed);
  s.samples = settings.samples;
  s.keep = settings.keep;
  const Node* scene = root.Find("scene");
  if (const Node* n = root.Find("set")) s.fixed = Assignments(*n, "set");
  if (const Node* n = root.Find("methods")) {
    s.methods = Methods(*n);
  } else {
    s.methods = {{"base", root.source, {}}};
  }
  if (const Node* n = root.Find("groups")) s.groups = Axes(*n, "groups", false);
  if (const Node* n = root.Find("grid")) s.grid = Axes(*n, "grid", true);
  if (const Node* n = root.Find("random")) s.random = RandomKeys(*n);
  if (const Node* n = root.Find("reject")) {
    s.reject = ReadChecked<RejectRules>(*n, "reject");
    s.reject_place = n->source;
    if (s.random.empty()) Fail(*n, "reject", "rejection rules need 'random' draws to redraw");
  }
  CheckDistinctKeys(s);

  // Counted in doubles: the integer product of many long axes could overflow.
  double runs = static_cast<double>(s.samples) * static_cast<double>(s.methods.size());
  for (const auto* axes : {&s.grid, &s.groups}) {
    for (const Axis& a : *axes) runs *= static_cast<double>(a.values.size());
  }
  if (runs > static_cast<double>(kMaxRuns)) {
    Fail(root, "runs", "the sweep has more than 2^31 runs (grid points x samples x group values x methods)");
  }

  s.base_scene = ResolveScene(*scene, settings.scene, file_label);
  std::string base_text;
  try {
    base_text = (read ? read : ReadFile(DefaultRead))(s.base_scene);
  } catch (const config::SceneError& e) {
    Fail(*scene, "scene", std::string("cannot read the base scene: ") + e.what());
  }
  s.base_hash = engine::Fnv1a64Hex(base_text);
  s.base_document = engine::ParseSceneDocument(base_text, s.base_scene);
  s.base_document.source = scene->source;  // blame the sweep's `scene` entry for the scene as a whole
  for (const Assignment& a : s.fixed) {
    config::SetNode(a.path, a.value, a.place, &s.base_document, engine::SceneOverrideSchema());
  }
  ListColumns(&s);
  return s;
}

SweepDefinition LoadSweepFromString(const std::string& text, const std::string& file_label, const ReadFile& read) {
  SweepDefinition s = ParseSweep(text, file_label, read);
  CheckRuns(s);
  return s;
}

SweepDefinition LoadSweep(const std::string& path) {
  const std::string text = config::ReadDocumentFile(path, "sweep");
  return LoadSweepFromString(text, path == "-" ? "<stdin>" : path);
}

}  // namespace testbed::sweep
