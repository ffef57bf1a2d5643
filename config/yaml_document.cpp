#include "config/yaml_document.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <sstream>

#include "config/config_issue.h"
#include "config/scene_error.h"

namespace testbed::config {
namespace {

// Marks are 0-based; a node that has no place is reported at 1:1.
Source At(const std::shared_ptr<const std::string>& label, const YAML::Mark& mark) {
  const bool null = mark.is_null() || mark.line < 0 || mark.column < 0;
  return {label, false, null ? 1 : mark.line + 1, null ? 1 : mark.column + 1};
}

bool IsQuoted(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "!"; }

std::string Describe(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a sequence";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  return "an empty value";
}

// Converts a yaml-cpp tree; `place` maps a yaml-cpp mark to a Source.
template <class Place>
Node Convert(const YAML::Node& y, const Source& where, const std::string& path, const Place& place) {
  switch (y.Type()) {
    case YAML::NodeType::Scalar: return Node::Scalar(y.Scalar(), IsQuoted(y), where);
    case YAML::NodeType::Sequence: {
      Node seq = Node::Sequence(where);
      for (size_t i = 0; i < y.size(); ++i) {
        const YAML::Node element = y[i];
        // yaml-cpp marks an empty element at the next token: blame the sequence instead.
        const Source at = element.IsNull() ? where : place(element.Mark());
        seq.items.push_back(Convert(element, at, IndexKey(path, i), place));
      }
      return seq;
    }
    case YAML::NodeType::Map: {
      Node map = Node::Map(where);
      for (auto it = y.begin(); it != y.end(); ++it) {
        const Source key_at = place(it->first.Mark());
        if (!it->first.IsScalar()) {
          throw SceneError(key_at, path.empty() ? "<root>" : path,
                           "map keys must be plain names, found " + Describe(it->first));
        }
        const std::string key = it->first.Scalar();
        const std::string child = ChildKey(path, key);
        if (const Node::Entry* first = map.FindEntry(key)) {
          throw SceneError(key_at, child,
                           "duplicate key '" + key + "' (first given at line " +
                               std::to_string(first->key_source.line) +
                               "); each key may appear once");
        }
        // Empty values are blamed on their key: yaml-cpp marks them at the next line.
        const Source value_at = it->second.IsNull() ? key_at : place(it->second.Mark());
        map.entries.push_back({key, key_at, Convert(it->second, value_at, child, place)});
      }
      return map;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  Node null;
  null.source = where;
  return null;
}

// Records where a document starts; the other parser events are of no interest.
class DocumentStartRecorder : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> start;

  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

struct DocumentStarts {
  std::optional<YAML::Mark> first;
  std::optional<YAML::Mark> second;
};

// Start marks of the first two documents. Not YAML::LoadAll: in yaml-cpp 0.7 it loops
// forever, allocating, on a stray top-level ',' (the parser never consumes the token and
// reports an endless series of null documents). Such a "second document" starts where
// the first one did, which is how ParseYamlDocument recognises it.
DocumentStarts ScanDocuments(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  DocumentStartRecorder first;
  if (!parser.HandleNextDocument(first)) return starts;
  starts.first = first.start;
  DocumentStartRecorder second;
  if (parser.HandleNextDocument(second)) starts.second = second.start;
  return starts;
}

}  // namespace

Node ParseYamlDocument(const std::string& text, const std::string& file_label,
                       std::string_view what, std::string_view keys_hint) {
  const auto label = std::make_shared<const std::string>(file_label);
  const auto place = [&label](const YAML::Mark& m) { return At(label, m); };
  YAML::Node root;
  DocumentStarts starts;
  try {
    root = YAML::Load(text);
    starts = ScanDocuments(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(place(e.mark), "<yaml>", "YAML syntax error: " + e.msg);
  }
  const std::string noun(what);
  if (starts.first && starts.second && starts.second->pos == starts.first->pos) {
    const auto pos = static_cast<size_t>(std::max(starts.first->pos, 0));
    std::string found = "input";
    if (pos < text.size()) found = {'\'', text[pos], '\''};
    throw SceneError(place(*starts.first), "<yaml>", "YAML syntax error: unexpected " + found);
  }
  if (!starts.first || root.IsNull()) {
    throw SceneError(place(starts.first.value_or(YAML::Mark::null_mark())), "<root>",
                     "the " + noun + " is empty; expected a map with at least " +
                         std::string(keys_hint));
  }
  if (starts.second) {
    throw SceneError(place(*starts.second), "<root>",
                     "found a second YAML document; a " + noun + " file holds exactly one");
  }
  if (!root.IsMap()) {
    throw SceneError(place(root.Mark()), "<root>",
                     "a " + noun + " must be a map of keys (" + std::string(keys_hint) +
                         ", ...), found " + Describe(root));
  }
  try {
    return Convert(root, place(root.Mark()), "", place);
  } catch (const YAML::Exception& e) {
    throw SceneError(place(e.mark), "<yaml>", e.msg);  // not expected; never let one escape
  }
}

Node ParseOptionValue(std::string_view value, const std::shared_ptr<const std::string>& option,
                      int first_column, const std::string& path) {
  // An option is one line: its places are columns, counted from the option's start.
  const auto place = [&option, first_column](const YAML::Mark& m) {
    const int column = m.is_null() || m.column < 0 ? 0 : m.column;
    return Source{option, true, 1, first_column + column};
  };
  const Source start{option, true, 1, first_column};
  try {
    const YAML::Node y = YAML::Load(std::string(value));
    return Convert(y, y.IsNull() ? start : place(y.Mark()), path, place);
  } catch (const YAML::Exception& e) {
    throw SceneError(place(e.mark), path, "YAML syntax error in the value: " + e.msg);
  }
}

}  // namespace testbed::config
