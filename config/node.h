// A configuration document as a tree of YAML values, each with the place it came from: a
// file's line and column, or a column of a command-line option. The schema reader, the
// overrides and the validation rules report problems at these places.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace testbed::config {

struct Source {
  std::shared_ptr<const std::string> label;  // the file's path, or the option as typed
  bool option = false;                       // label is a command-line option
  int line = 1;                              // 1-based
  int column = 1;                            // 1-based
};

struct Node {
  enum class Kind { kNull, kScalar, kSequence, kMap };
  struct Entry;

  Kind kind = Kind::kNull;
  std::string text;     // kScalar: the scalar as written (without quotes)
  bool quoted = false;  // kScalar: written in quotes (so never a number or boolean)
  Source source;        // for an empty value: the place of its key
  std::vector<Node> items;     // kSequence
  std::vector<Entry> entries;  // kMap, in document order

  bool IsNull() const { return kind == Kind::kNull; }
  bool IsScalar() const { return kind == Kind::kScalar; }
  bool IsSequence() const { return kind == Kind::kSequence; }
  bool IsMap() const { return kind == Kind::kMap; }

  const Entry* FindEntry(std::string_view key) const;
  Entry* FindEntry(std::string_view key);
  const Node* Find(std::string_view key) const;

  // For "expected X, found Y": "a map", "'abc'", "a sequence of 2 elements", ...
  std::string Describe() const;

  static Node Scalar(std::string text, bool quoted, Source source);
  static Node Map(Source source);
  static Node Sequence(Source source);
};

struct Node::Entry {
  std::string key;
  Source key_source;
  Node value;
};

// Whether two trees hold the same values (kinds, texts, quoting, keys in order), wherever
// they came from; an absent tree equals only an absent one.
bool SameValue(const Node& a, const Node& b);
bool SameValue(const std::optional<Node>& a, const std::optional<Node>& b);

}  // namespace testbed::config
