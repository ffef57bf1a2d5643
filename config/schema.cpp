#include "config/schema.h"

#include <algorithm>

#include "config/yaml_writer.h"

namespace testbed::config {
namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

void CheckKeys(const Node& map, const std::string& path, const KeySets& keys) {
  std::vector<std::string> candidates = keys.active;
  for (const auto& [key, excluded] : keys.inactive) candidates.push_back(key);
  for (const Node::Entry& e : map.entries) {
    if (Contains(keys.active, e.key)) continue;
    const std::string at = ChildKey(path, e.key);
    for (const auto& [key, excluded] : keys.inactive) {
      if (key != e.key) continue;
      std::vector<std::string> uses;
      for (const std::string& k : keys.active) {
        if (!Contains(keys.discriminators, k)) uses.push_back(k);
      }
      const std::string listed =
          !uses.empty() ? Join(uses) : keys.active.empty() ? "nothing" : "nothing else";
      Fail(e.key_source, at, Quoted(e.key) + " is not used by " + excluded + " (it uses: " + listed + ")");
    }
    const std::string suggestion = DidYouMean(e.key, candidates);
    Fail(e.key_source, at,
         "unknown key " + Quoted(e.key) +
             (suggestion.empty() ? "; allowed here: " + Join(keys.active) : suggestion));
  }
}

void FailMissing(const Node& map, const std::string& path, std::string_view key,
                 const std::string& hint) {
  const std::string where = path.empty() ? "the scene" : "'" + path + "'";
  Fail(map, ChildKey(path, key),
       "missing required key '" + std::string(key) + "' in " + where +
           (hint.empty() ? "" : " (" + hint + ")"));
}

std::string FlowText(const Node& node) { return WriteFlow(node); }

}  // namespace testbed::config
