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

}  // namespace testbed::config
