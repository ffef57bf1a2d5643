#include "config/yaml_tree_builder.h"

#include <utility>

#include "config/config_issue.h"
#include "config/scalars.h"

namespace testbed::config {
namespace {

// Maps with more entries than this find repeated keys through a hash index.
constexpr std::size_t kLinearKeySearch = 16;

// For "found X" in messages about the document's shape.
std::string Shape(const Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a sequence";
  if (n.IsScalar()) return Quoted(n.text);
  return "an empty value";
}

std::size_t CountValues(const Node& n) {
  std::size_t count = 1;
  for (const Node& item : n.items) count += CountValues(item);
  for (const Node::Entry& e : n.entries) count += CountValues(e.value);
  return count;
}

std::size_t Size(const Node& n) { return n.IsMap() ? n.entries.size() : n.items.size(); }

constexpr const char* kYamlTagPrefix = "tag:yaml.org,2002:";
constexpr const char* kAcceptedTags = "!!str, !!int, !!float, !!bool, !!null, !!map and !!seq";

// How a message shows a tag: `!!int` for the core schema's, else as written.
std::string ShownTag(const std::string& tag) {
  const std::string prefix = kYamlTagPrefix;
  return tag.compare(0, prefix.size(), prefix) == 0 ? "!!" + tag.substr(prefix.size()) : tag;
}

std::string Refused(const std::string& tag) {
  return "the YAML tag " + ShownTag(tag) + " is not accepted (only " + kAcceptedTags +
         ", each on a value of its type)";
}

std::string Mismatch(const std::string& tag, const std::string& found) {
  return "the YAML tag " + ShownTag(tag) + " is on " + found + ", not a value of its type";
}

// Whether `text` reads as the scalar the core-schema tag names, by config/scalars.h's rules.
bool ScalarOfType(const std::string& type, const std::string& text) {
  if (type == "str") return true;
  if (type == "null") return text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL";
  if (type == "bool") return IsBoolText(text);
  if (type == "int") return IsIntegerText(text);
  return type == "float" && IsNumberText(text);
}

}  // namespace

// "?" is no tag, "!" the non-specific one (a quoted scalar).
std::optional<std::string> YamlTreeBuilder::TagProblem(const std::string& tag, const std::string& text) {
  if (tag == "?" || tag == "!" || tag.empty()) return std::nullopt;
  const std::string prefix = kYamlTagPrefix;
  if (tag.compare(0, prefix.size(), prefix) != 0) return Refused(tag);
  const std::string type = tag.substr(prefix.size());
  if (type == "map" || type == "seq") return Mismatch(tag, Quoted(text));
  if (type != "str" && type != "int" && type != "float" && type != "bool" && type != "null") return Refused(tag);
  if (!ScalarOfType(type, text)) return Mismatch(tag, Quoted(text));
  return std::nullopt;
}

std::optional<std::string> YamlTreeBuilder::CollectionTagProblem(const std::string& tag, const std::string& kind) {
  if (tag == "?" || tag == "!" || tag.empty() || tag == kYamlTagPrefix + kind) return std::nullopt;
  const std::string prefix = kYamlTagPrefix;
  if (tag.compare(0, prefix.size(), prefix) != 0) return Refused(tag);
  const std::string type = tag.substr(prefix.size());
  if (type == "str" || type == "int" || type == "float" || type == "bool" || type == "null" || type == "map" ||
      type == "seq") {
    return Mismatch(tag, kind == "map" ? "a map" : "a sequence");
  }
  return Refused(tag);
}

YamlTreeBuilder::YamlTreeBuilder(PlaceFn place, std::string root_path, Source empty_root_source)
    : place_(std::move(place)), root_path_(std::move(root_path)), empty_root_source_(std::move(empty_root_source)) {
  root_.source = empty_root_source_;
}

void YamlTreeBuilder::OnDocumentStart(const YAML::Mark& mark) { start_ = mark; }

void YamlTreeBuilder::OnAnchor(const YAML::Mark&, const std::string& anchor_name) {
  pending_anchor_name_ = anchor_name;
}

void YamlTreeBuilder::OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) {
  Count(1, mark);
  Node null;
  null.source = place_(mark);
  Add(std::move(null), anchor);
}

void YamlTreeBuilder::OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                               const std::string& value) {
  Count(1, mark);
  if (value.find('\0') != std::string::npos) {
    RecordKeyError(SceneError(place_(mark), ValuePath(), "a NUL character in a value (it would cut a path or name short)"));
  }
  const std::optional<std::string> wrong = TagProblem(tag, value);
  if (wrong) RecordKeyError(SceneError(place_(mark), ValuePath(), *wrong));
  if (tag == kYamlTagPrefix + std::string("null")) {  // `!!null`, `!!null ~`: an empty value
    Node null;
    null.source = place_(mark);
    Add(std::move(null), anchor);
    return;
  }
  // Quoted (the parser tags it "!"), or tagged as a string (`!!str 2`): never a number.
  const bool quoted = tag == "!" || tag == kYamlTagPrefix + std::string("str");
  Add(Node::Scalar(value, quoted, place_(mark)), anchor);
}

void YamlTreeBuilder::OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                                      YAML::EmitterStyle::value) {
  Count(1, mark);
  if (const std::optional<std::string> wrong = CollectionTagProblem(tag, "seq")) {
    RecordKeyError(SceneError(place_(mark), ValuePath(), *wrong));
  }
  Open(Node::Sequence(place_(mark)), anchor);
}

void YamlTreeBuilder::OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                                 YAML::EmitterStyle::value) {
  Count(1, mark);
  if (const std::optional<std::string> wrong = CollectionTagProblem(tag, "map")) {
    RecordKeyError(SceneError(place_(mark), ValuePath(), *wrong));
  }
  Open(Node::Map(place_(mark)), anchor);
}

std::string YamlTreeBuilder::ValuePath() const {
  const std::string path = NextPath();
  return path.empty() ? "<yaml>" : path;
}

void YamlTreeBuilder::OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) {
  if (anchor == 0 || anchor > anchors_.size() || !anchors_[anchor - 1].complete) {
    const std::string name = anchor == 0 || anchor > anchors_.size() ? "" : anchors_[anchor - 1].name;
    const std::string path = NextPath();
    throw SceneError(place_(mark), path.empty() ? "<yaml>" : path,
                     "the alias *" + name + " lies inside the value that its anchor &" + name +
                         " names; a value cannot contain itself");
  }
  const Anchor& a = anchors_[anchor - 1];
  const Node& named = a.key_copy ? *a.key_copy : Resolve(a.path);
  Count(CountValues(named), mark);
  Node copy = named;
  copy.source = a.source;
  Add(std::move(copy), 0);
}

void YamlTreeBuilder::Count(std::size_t values, const YAML::Mark& mark) {
  values_ += values;
  if (values_ <= kMaxDocumentValues) return;
  const std::string path = NextPath();
  throw SceneError(place_(mark), path.empty() ? "<yaml>" : path,
                   "the document holds more than " + std::to_string(kMaxDocumentValues) +
                       " values (maps, sequences and scalars, an alias counting as a copy of what it names)");
}

void YamlTreeBuilder::Open(Node node, YAML::anchor_t anchor) {
  Frame frame;
  frame.anchor = anchor;
  if (!frames_.empty()) {
    const Frame& parent = frames_.back();
    frame.in_key = parent.in_key || (parent.node.IsMap() && !parent.key);
    frame.index_in_parent = Size(parent.node);
  }
  if (anchor != 0) {
    if (anchors_.size() < anchor) anchors_.resize(anchor);
    anchors_[anchor - 1].name = pending_anchor_name_;
  }
  frame.node = std::move(node);
  frames_.push_back(std::move(frame));
}

void YamlTreeBuilder::Close() {
  Frame frame = std::move(frames_.back());
  frames_.pop_back();
  Add(std::move(frame.node), frame.anchor);
}

void YamlTreeBuilder::Add(Node node, YAML::anchor_t anchor) {
  if (anchor != 0) {
    const bool is_key =
        !frames_.empty() && (frames_.back().in_key || (frames_.back().node.IsMap() && !frames_.back().key));
    Register(anchor, node, is_key);
  }
  if (frames_.empty()) {
    root_ = std::move(node);
    if (root_.IsNull()) root_.source = empty_root_source_;
    return;
  }
  Frame& parent = frames_.back();
  if (parent.node.IsSequence()) {
    // yaml-cpp marks an empty element at the next token: blame the sequence instead.
    if (node.IsNull()) node.source = parent.node.source;
    parent.node.items.push_back(std::move(node));
  } else if (!parent.key) {
    AddKey(parent, std::move(node));
  } else {
    AddValue(parent, std::move(node));
  }
}

void YamlTreeBuilder::AddKey(Frame& parent, Node key) {
  if (!parent.in_key) {
    if (!key.IsScalar()) {
      const std::string path = CurrentPath();
      RecordKeyError(SceneError(key.source, path.empty() ? "<root>" : path,
                                "map keys must be plain names, found " + Shape(key)));
    } else {
      const Node::Entry* first = nullptr;
      if (parent.node.entries.size() <= kLinearKeySearch) {
        first = parent.node.FindEntry(key.text);
      } else if (const auto it = parent.key_index.find(key.text); it != parent.key_index.end()) {
        first = &parent.node.entries[it->second];
      }
      if (first) {
        RecordKeyError(SceneError(key.source, ChildKey(CurrentPath(), key.text),
                                  "duplicate key '" + key.text + "' (first given at line " +
                                      std::to_string(first->key_source.line) + "); each key may appear once"));
      }
    }
  }
  parent.key = std::move(key);
}

void YamlTreeBuilder::AddValue(Frame& parent, Node value) {
  Node& key = *parent.key;
  // Empty values are blamed on their key: yaml-cpp marks them at the next line.
  if (value.IsNull()) value.source = key.source;
  std::vector<Node::Entry>& entries = parent.node.entries;
  entries.push_back({std::move(key.text), std::move(key.source), std::move(value)});
  parent.key.reset();
  if (entries.size() == kLinearKeySearch + 1) {
    for (std::size_t i = 0; i < entries.size(); ++i) parent.key_index.emplace(entries[i].key, i);
  } else if (entries.size() > kLinearKeySearch + 1) {
    parent.key_index.emplace(entries.back().key, entries.size() - 1);
  }
}

void YamlTreeBuilder::Register(YAML::anchor_t anchor, const Node& node, bool is_key) {
  if (anchors_.size() < anchor) anchors_.resize(anchor);  // a scalar's anchor, first seen here
  Anchor& a = anchors_[anchor - 1];
  if (a.name.empty()) a.name = pending_anchor_name_;
  a.complete = true;
  a.source = node.source;
  if (is_key) {
    a.key_copy = node;
    return;
  }
  // The node's place once added: below the open containers, after what the innermost holds.
  a.path.clear();
  for (std::size_t d = 1; d < frames_.size(); ++d) a.path.push_back(static_cast<std::uint32_t>(frames_[d].index_in_parent));
  if (!frames_.empty()) a.path.push_back(static_cast<std::uint32_t>(Size(frames_.back().node)));
}

// Follows a path from the root: through the open containers while the path runs along them,
// then through complete values.
const Node& YamlTreeBuilder::Resolve(const std::vector<std::uint32_t>& path) const {
  const Node* n = frames_.empty() ? &root_ : &frames_.front().node;
  std::size_t depth = 0;  // n is frames_[depth].node while on the open containers
  bool open = !frames_.empty();
  for (const std::uint32_t i : path) {
    if (i < Size(*n)) {
      n = n->IsMap() ? &n->entries[i].value : &n->items[i];
      open = false;
    } else if (open && depth + 1 < frames_.size()) {
      n = &frames_[++depth].node;
    } else {
      throw std::logic_error("YamlTreeBuilder: an anchor's path leads nowhere");
    }
  }
  return *n;
}

std::string YamlTreeBuilder::PathOf(std::size_t depth) const {
  std::string path = root_path_;
  for (std::size_t d = 1; d <= depth; ++d) {
    const Frame& parent = frames_[d - 1];
    if (parent.node.IsSequence()) {
      path = IndexKey(path, frames_[d].index_in_parent);
    } else if (parent.key) {
      path = ChildKey(path, parent.key->text);
    }
  }
  return path;
}

std::string YamlTreeBuilder::CurrentPath() const { return frames_.empty() ? root_path_ : PathOf(frames_.size() - 1); }

std::string YamlTreeBuilder::NextPath() const {
  if (frames_.empty()) return root_path_;
  const Frame& top = frames_.back();
  if (top.node.IsSequence()) return IndexKey(CurrentPath(), top.node.items.size());
  return top.key ? ChildKey(CurrentPath(), top.key->text) : CurrentPath();
}

void YamlTreeBuilder::RecordKeyError(SceneError error) {
  if (!key_error_) key_error_ = std::move(error);
}

}  // namespace testbed::config
