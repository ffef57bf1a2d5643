#include "config/node.h"

#include <utility>

#include "config/config_issue.h"

namespace testbed::config {

const Node::Entry* Node::FindEntry(std::string_view key) const {
  for (const Entry& e : entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

Node::Entry* Node::FindEntry(std::string_view key) {
  for (Entry& e : entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

const Node* Node::Find(std::string_view key) const {
  const Entry* e = FindEntry(key);
  return e ? &e->value : nullptr;
}

std::string Node::Describe() const {
  switch (kind) {
    case Kind::kNull: return "an empty value";
    case Kind::kMap: return "a map";
    case Kind::kSequence:
      return "a sequence of " + std::to_string(items.size()) +
             (items.size() == 1 ? " element" : " elements");
    case Kind::kScalar: return quoted ? "the quoted string " + Quoted(text, '"') : Quoted(text);
  }
  return "nothing";
}

Node Node::Scalar(std::string text, bool quoted, Source source) {
  Node n;
  n.kind = Kind::kScalar;
  n.text = std::move(text);
  n.quoted = quoted;
  n.source = std::move(source);
  return n;
}

Node Node::Map(Source source) {
  Node n;
  n.kind = Kind::kMap;
  n.source = std::move(source);
  return n;
}

Node Node::Sequence(Source source) {
  Node n;
  n.kind = Kind::kSequence;
  n.source = std::move(source);
  return n;
}

bool SameValue(const Node& a, const Node& b) {
  if (a.kind != b.kind || a.text != b.text || a.quoted != b.quoted) return false;
  if (a.items.size() != b.items.size() || a.entries.size() != b.entries.size()) return false;
  for (size_t i = 0; i < a.items.size(); ++i) {
    if (!SameValue(a.items[i], b.items[i])) return false;
  }
  for (size_t i = 0; i < a.entries.size(); ++i) {
    if (a.entries[i].key != b.entries[i].key || !SameValue(a.entries[i].value, b.entries[i].value)) return false;
  }
  return true;
}

bool SameValue(const std::optional<Node>& a, const std::optional<Node>& b) {
  if (!a || !b) return !a && !b;
  return SameValue(*a, *b);
}

}  // namespace testbed::config
