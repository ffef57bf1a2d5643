#include "config/overrides.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <utility>

#include "config/scalars.h"
#include "config/yaml_document.h"

namespace testbed::config {
namespace {

// One override being applied: its text, the place of its pieces, its errors.
class Application {
 public:
  explicit Application(const Override& o)
      : label_(std::make_shared<const std::string>(
            !o.label.empty() ? o.label : (o.kind == Override::Kind::kSet ? "--set " : "--unset ") + o.text)),
        offset_(static_cast<int>(label_->size() - o.text.size())) {}

  // Messages about a tree set from another document (SetNode) are placed at `at`.
  explicit Application(const Source& at) : label_(at.label), offset_(0), fixed_(at) {}

  Source At(int column) const { return fixed_ ? *fixed_ : Source{label_, true, 1, column}; }
  int Column(size_t index_in_text) const { return offset_ + 1 + static_cast<int>(index_in_text); }
  [[noreturn]] void Fail(int column, const std::string& key, const std::string& message) const {
    config::Fail(At(column), key, message);
  }
  const std::shared_ptr<const std::string>& label() const { return label_; }

 private:
  std::shared_ptr<const std::string> label_;
  int offset_;  // columns before the text in the label ("--set " = 6)
  std::optional<Source> fixed_;
};

KeyPath ParsePath(const Application& app, std::string_view key_text) {
  std::string error;
  int column = app.Column(0);
  KeyPath path = ParseKeyPath(key_text, app.Column(0), &error, &column);
  if (path.empty()) app.Fail(column, "<option>", "bad key '" + std::string(key_text) + "': " + error);
  return path;
}

KeyPath Prefix(const KeyPath& path, size_t n) { return KeyPath(path.begin(), path.begin() + static_cast<long>(n)); }

// The longest declared prefix of an undeclared path.
size_t KnownPrefix(const KeyPath& path, const OverrideSchema& schema) {
  size_t known = 0;
  while (known < path.size() && schema.declared(Prefix(path, known + 1))) ++known;
  return known;
}

void CheckDeclared(const Application& app, const KeyPath& path, const OverrideSchema& schema) {
  if (schema.declared(path)) return;
  app.Fail(path[KnownPrefix(path, schema)].column, FormatKeyPath(path, path.size()), UndeclaredKeyMessage(path, schema));
}

std::string KindOf(const Node& n) {
  return n.IsMap() ? "a map" : n.IsSequence() ? "a sequence" : n.Describe();
}

// The node at segment i of the path, created when absent (maps) or appended (index = size);
// a sequence the document leaves at its default starts from `before`'s effective value.
Node* Step(const Application& app, const KeyPath& path, size_t i, Node* at, const Node& before,
           const OverrideSchema& schema) {
  const KeySegment& seg = path[i];
  const std::string parent = FormatKeyPath(path, i);
  if (!seg.is_index()) {
    if (at->IsNull()) *at = Node::Map(app.At(seg.column));
    if (!at->IsMap()) {
      app.Fail(seg.column, FormatKeyPath(path, i + 1),
               "cannot set a key in '" + parent + "': it is " + KindOf(*at) + ", not a map");
    }
    if (Node::Entry* e = at->FindEntry(seg.key)) return &e->value;
    Node value;
    value.source = app.At(seg.column);
    at->entries.push_back({seg.key, app.At(seg.column), std::move(value)});
    return &at->entries.back().value;
  }
  if (at->IsNull()) {
    const std::optional<Node> effective = schema.effective(before, Prefix(path, i));
    const Source here = app.At(seg.column);
    *at = effective && effective->IsSequence() ? *effective : Node::Sequence(here);
    at->source = here;
    for (Node& item : at->items) item.source = here;  // defaults are blamed on the option
  }
  if (!at->IsSequence()) {
    app.Fail(seg.column, FormatKeyPath(path, i + 1),
             "cannot index '" + parent + "': it is " + KindOf(*at) + ", not a sequence");
  }
  if (seg.index < at->items.size()) return &at->items[seg.index];
  if (seg.index > at->items.size()) {
    app.Fail(seg.column, FormatKeyPath(path, i + 1),
             "index " + std::to_string(seg.index) + " is out of range: '" + parent + "' has " +
                 std::to_string(at->items.size()) + " entries (" + parent + "[" +
                 std::to_string(at->items.size()) + "] appends one)");
  }
  Node value;
  value.source = app.At(seg.column);
  at->items.push_back(std::move(value));
  return &at->items.back();
}

// Puts `value` at `path`, creating what is missing on the way.
void Place(const Application& app, const KeyPath& path, Node value, Node* root, const OverrideSchema& schema) {
  // The document before any change, for the defaults of sequences it leaves unset (only
  // an index segment needs it: most paths are copied from nothing).
  const bool indexed = std::any_of(path.begin(), path.end(), [](const KeySegment& s) { return s.is_index(); });
  const Node before = indexed ? *root : Node{};
  Node* at = root;
  for (size_t i = 0; i < path.size(); ++i) at = Step(app, path, i, at, before, schema);
  const Source key_place = at->source;
  *at = std::move(value);
  if (at->IsNull()) at->source = key_place;  // an empty value is blamed on its key
}

void ApplySet(const Override& o, Node* root, const OverrideSchema& schema) {
  const Application app(o);
  const size_t eq = o.text.find('=');
  if (eq == std::string::npos) {
    app.Fail(app.Column(0), "<option>", "expected KEY=VALUE, e.g. --set controller.cost=ppf");
  }
  const KeyPath path = ParsePath(app, std::string_view(o.text).substr(0, eq));
  // Unknown keys are left to the reader, which knows the variants and suggests spellings;
  // the first segment is checked here so that a typo there names the option.
  if (!schema.declared(Prefix(path, 1))) CheckDeclared(app, path, schema);
  Node value = ParseOptionValue(std::string_view(o.text).substr(eq + 1), app.label(), app.Column(eq + 1),
                                FormatKeyPath(path, path.size()));
  Place(app, path, std::move(value), root, schema);
}

void ApplyUnset(const Override& o, Node* root, const OverrideSchema& schema) {
  const Application app(o);
  const KeyPath path = ParsePath(app, o.text);
  CheckDeclared(app, path, schema);
  Node* at = root;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const KeySegment& seg = path[i];
    if (seg.is_index()) {
      if (!at->IsSequence() || seg.index >= at->items.size()) return;
      at = &at->items[seg.index];
    } else {
      Node::Entry* e = at->IsMap() ? at->FindEntry(seg.key) : nullptr;
      if (!e) return;
      at = &e->value;
    }
  }
  const KeySegment& last = path.back();
  if (last.is_index()) {
    if (at->IsSequence() && last.index < at->items.size()) {
      at->items.erase(at->items.begin() + static_cast<long>(last.index));
    }
  } else if (at->IsMap()) {
    std::erase_if(at->entries, [&last](const Node::Entry& e) { return e.key == last.key; });
  }
}

}  // namespace

Override Set(std::string text, std::string label) {
  return {Override::Kind::kSet, std::move(text), std::move(label)};
}

Override Unset(std::string text, std::string label) {
  return {Override::Kind::kUnset, std::move(text), std::move(label)};
}

std::optional<Node> FindNode(const Node& root, const KeyPath& path) {
  const Node* at = &root;
  for (const KeySegment& seg : path) {
    if (seg.is_index()) {
      if (!at->IsSequence() || seg.index >= at->items.size()) return std::nullopt;
      at = &at->items[seg.index];
    } else {
      at = at->IsMap() ? at->Find(seg.key) : nullptr;
      if (!at) return std::nullopt;
    }
  }
  return *at;
}

std::string UndeclaredKeyMessage(const KeyPath& path, const OverrideSchema& schema) {
  if (schema.declared(path)) return "";
  const size_t known = KnownPrefix(path, schema);
  const std::string suggestion = known == 0 ? DidYouMean(path[0].key, schema.top_level_keys) : "";
  return "the scene format has no key '" + FormatKeyPath(path, known + 1) + "'" + suggestion;
}

void SetNode(const KeyPath& path, Node value, const Source& at, Node* root, const OverrideSchema& schema) {
  Place(Application(at), path, std::move(value), root, schema);
}

void ApplyOverrides(const std::vector<Override>& overrides, Node* root, const OverrideSchema& schema) {
  for (const Override& o : overrides) {
    if (o.kind == Override::Kind::kSet) {
      ApplySet(o, root, schema);
    } else {
      ApplyUnset(o, root, schema);
    }
  }
}

}  // namespace testbed::config
