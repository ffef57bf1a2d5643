#include "sweep/sweep_loader.h"

#include "scene/law_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "config/config_issue.h"
#include "config/overrides.h"
#include "config/range.h"
#include "config/scalars.h"
#include "config/schema.h"
#include "config/yaml_document.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"
#include "scene/scene_validation.h"

namespace testbed::sweep {
namespace {

using config::Fail;
using config::Node;

constexpr std::int64_t kMaxRuns = std::int64_t{1} << 31;

// A scene key path written as a key of the sweep file, checked against the scene schema.
// Its text in columns and messages is FormatKeyPath's (`obstacles[0]` for `obstacles[00]`).
config::KeyPath SceneKey(const Node::Entry& e, const std::string& section) {
  std::string error;
  config::Source at = e.key_source;  // moved to the fault: a key is one line
  const config::KeyPath path = config::ParseKeyPath(e.key, e.key_source.column, &error, &at.column);
  const std::string where = config::ChildKey(section, e.key);
  if (path.empty()) Fail(at, where, "bad scene key '" + e.key + "': " + error);
  const std::string problem = config::UndeclaredKeyMessage(path, scene::SceneOverrideSchema());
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
    config::KeyPath path = SceneKey(e, section);
    out.push_back({config::FormatKeyPath(path, path.size()), std::move(path), e.key_source, e.value});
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
  config::KeyPath path = SceneKey(e, section);
  Axis axis{config::FormatKeyPath(path, path.size()), std::move(path), e.key_source, {}, {}};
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

// A sweep's or a method's name: a name as a scene's (scene::ValidateSceneName: it names
// files and columns), of at most 64 bytes so that a run's `<name>-<index>` is one too.
constexpr size_t kMaxSweepNameBytes = 64;
void CheckName(const std::string& name, const config::Source& at, const std::string& key) {
  if (const config::MaybeIssue issue = scene::ValidateSceneName(name, key)) Fail(at, key, issue->message);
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
  return out;
}

std::vector<RandomKey> RandomKeys(const Node& map) {
  std::vector<RandomKey> out;
  for (const Node::Entry& e : MapOf(map, "random", "a map of scene keys to distributions").entries) {
    config::KeyPath path = SceneKey(e, "random");
    const std::string text = config::FormatKeyPath(path, path.size());
    const std::string key = config::ChildKey("random", text);
    RandomKey r{text, std::move(path), e.key_source, RandomValue::Parse(e.value, key)};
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

// Whether `inner` lies strictly inside `outer` (`controller.cost` inside `controller`).
bool Inside(const config::KeyPath& inner, const config::KeyPath& outer) {
  return inner.size() > outer.size() && config::PathsOverlap(inner, outer);
}

// Which value wins must never be hidden, and a varied key's column must say what ran.
// Keys are compared as parsed paths (`obstacles[00]` is `obstacles[0]`), in the order
// they are applied: set, then a method's, then groups, grid and random. A varied key
// overlaps no other varied key (nor lies inside one: their columns would share a name);
// no two entries of one section overlap; and a later entry may lie inside an earlier one
// (the method sets `controller`, the grid varies `controller.apf.w`) but never replace it
// or stand for it. The methods, each the alternative of the others, are compared only with
// the other sections.
void CheckDistinctKeys(const SweepDefinition& s) {
  struct Seen {
    const config::KeyPath* path;
    std::string key, section;
    int stage;             // 0 set, 1 a method, 2 groups, grid or random
    const Method* method;  // the method setting it, or none
  };
  std::vector<Seen> seen;
  const auto add = [&seen](const config::KeyPath& path, const std::string& key, const config::Source& place,
                           const std::string& section, int stage, const Method* method) {
    for (const Seen& earlier : seen) {
      if ((method && earlier.method && method != earlier.method) || !config::PathsOverlap(path, *earlier.path)) {
        continue;
      }
      const std::string where = config::ChildKey(section, key);
      if (stage == 2 && earlier.stage == 2) {
        Fail(place, where, "'" + key + "' overlaps '" + earlier.key + "' of " + earlier.section +
                               ": a key may be varied once (by grid, groups or random), and not inside another "
                               "varied key");
      }
      if (stage == earlier.stage) {
        Fail(place, where, "'" + key + "' overlaps '" + earlier.key + "' of " + earlier.section +
                               ": set each scene key once, and not inside another");
      }
      if (!Inside(path, *earlier.path)) {
        Fail(place, where, "'" + key + "' would replace '" + earlier.key + "' of " + earlier.section +
                               ", applied before it: a key set by set or a method may be varied or set again only "
                               "inside it");
      }
    }
    seen.push_back({&path, key, section, stage, method});
  };
  for (const Assignment& a : s.fixed) add(a.path, a.key, a.place, "set", 0, nullptr);
  for (const Method& m : s.methods) {
    for (const Assignment& a : m.sets) add(a.path, a.key, a.place, config::ChildKey("methods", m.name), 1, &m);
  }
  for (const Axis& a : s.groups) add(a.path, a.key, a.place, "groups", 2, nullptr);
  for (const Axis& a : s.grid) add(a.path, a.key, a.place, "grid", 2, nullptr);
  for (const RandomKey& r : s.random) add(r.path, r.key, r.place, "random", 2, nullptr);
}

std::string ResolveScene(const Node& n, const std::string& given, const std::string& file_label) {
  if (given.empty()) Fail(n, "scene", "name the base scene file");
  const std::filesystem::path p(given);
  if (p.is_absolute() || file_label.empty() || file_label == "<stdin>") return given;
  return (std::filesystem::path(file_label).parent_path() / p).lexically_normal().string();
}

std::string DefaultRead(const std::string& path) { return config::ReadDocumentFile(path, "scene"); }

// With kLoad, the law of a run's scene built and kept in *s, its run values added to
// law_columns (the first time each name appears), a plug-in's library hash recorded.
void AddLaw(const scene::ValidScene& scene, Laws laws, SweepDefinition* s) {
  if (laws != Laws::kLoad) return;
  std::shared_ptr<const controllers::Controller> law = scene::LoadLaw(scene);
  for (const controllers::DiagnosticColumn& c : law->Diagnostics().run) {
    if (std::find(s->law_columns.begin(), s->law_columns.end(), c.name) == s->law_columns.end()) {
      s->law_columns.push_back(c.name);
    }
  }
  if (const auto* plugin = std::get_if<controllers::PluginConfig>(&scene->controller.law)) {
    // One law per library is enough to keep it loaded.
    if (s->library_sha256.emplace(plugin->library, plugin->library_sha256).second) s->loaded_laws.push_back(std::move(law));
  }
}

// One run materialised (rejected draws are the rejection rules' fault) and, with kLoad,
// its law built.
void CheckRun(SweepDefinition* s, std::int64_t run, Laws laws) {
  try {
    AddLaw(Materialize(*s, run).scene, laws, s);
  } catch (const RejectedDraws& e) {
    throw config::SceneError(s->reject_place, "reject", e.what());
  }
}

// The run with every index at 0 but digit `value` of axis `k` (the first axis outermost).
std::int64_t AxisRun(const std::vector<Axis>& axes, size_t k, size_t value, std::int64_t stride) {
  std::int64_t inner = 1;
  for (size_t j = k + 1; j < axes.size(); ++j) inner *= static_cast<std::int64_t>(axes[j].values.size());
  return static_cast<std::int64_t>(value) * inner * stride;
}

}  // namespace

void CheckRuns(SweepDefinition* sweep, Laws laws) {
  const SweepDefinition& s = *sweep;
  const auto methods = static_cast<std::int64_t>(s.methods.size());
  CheckRun(sweep, 0, laws);  // the base point: first of everything, sample 0 with the rejection rules
  for (std::int64_t m = 1; m < methods; ++m) CheckRun(sweep, m, laws);
  for (size_t k = 0; k < s.groups.size(); ++k) {
    for (size_t v = 1; v < s.groups[k].values.size(); ++v) CheckRun(sweep, AxisRun(s.groups, k, v, methods), laws);
  }
  const std::int64_t per_point = s.samples * s.GroupCombos() * methods;
  for (size_t k = 0; k < s.grid.size(); ++k) {
    for (size_t v = 1; v < s.grid[k].values.size(); ++v) CheckRun(sweep, AxisRun(s.grid, k, v, per_point), laws);
  }
  for (size_t key = 0; key < s.random.size(); ++key) {
    const std::vector<int> variants = s.random[key].value.PinVariants();
    for (size_t d = 0; d < variants.size(); ++d) {
      for (int v = 0; v < variants[d]; ++v) AddLaw(CheckSupport(s, key, {static_cast<int>(d), v}).scene, laws, sweep);
    }
  }
}

void CheckEveryRun(const SweepDefinition& s, const std::function<void(std::int64_t done, std::int64_t total)>& progress) {
  SweepDefinition built = s;  // what building every run's law records stays with this check
  const std::int64_t total = s.RunCount();
  for (std::int64_t run = 0; run < total; ++run) {
    CheckRun(&built, run, Laws::kLoad);
    if (progress) progress(run + 1, total);
  }
}

SweepDefinition ParseSweep(const std::string& text, const std::string& file_label, const ReadFile& read) {
  const Node root = config::ParseYamlDocument(text, file_label, "sweep", "name, scene and what varies");
  SweepDefinition s;
  s.file = file_label;
  s.sweep_hash = scene::Fnv1a64Hex(text);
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
    if (std::find(sections.begin(), sections.end(), e.key) == sections.end()) {
      fixed_keys.entries.push_back(e);
    } else if (e.value.IsMap() && e.value.entries.empty()) {
      Fail(e.key_source, e.key, "'" + e.key + "' is empty: give it at least one entry, or leave it out");
    }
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
  s.base_hash = scene::Fnv1a64Hex(base_text);
  s.base_document = scene::ParseSceneDocument(base_text, s.base_scene);
  s.base_document.source = scene->source;  // blame the sweep's `scene` entry for the scene as a whole
  for (const Assignment& a : s.fixed) {
    try {
      config::SetNode(a.path, a.value, a.place, &s.base_document, scene::SceneOverrideSchema());
    } catch (const config::SceneError& e) {  // named as the sweep file names it
      throw config::SceneError(a.place, config::ChildKey("set", a.key), e.message());
    }
  }
  ListColumns(&s);
  return s;
}

SweepDefinition LoadSweepFromString(const std::string& text, const std::string& file_label, const ReadFile& read,
                                    Laws laws) {
  SweepDefinition s = ParseSweep(text, file_label, read);
  CheckRuns(&s, laws);
  return s;
}

SweepDefinition LoadSweep(const std::string& path, Laws laws) {
  const std::string text = config::ReadDocumentFile(path, "sweep");
  return LoadSweepFromString(text, config::DocumentLabel(path), {}, laws);
}

}  // namespace testbed::sweep
