// Codecs: how one C++ type of a configuration is read from a Node, written back, checked
// against its declared bound, typed and documented. One per type: numbers, integers,
// booleans, strings, fixed-length vectors, named enumerations, optionals, sequences, and
// structs with a schema (MapCodec, defined in config/schema.h).
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/config_issue.h"
#include "config/doc_table.h"
#include "config/enum_names.h"
#include "config/field_info.h"
#include "config/key_path.h"
#include "config/node.h"
#include "config/range.h"
#include "config/scalars.h"
#include "config/schema_fwd.h"

namespace testbed::config {

// A struct T has a schema when `SchemaOf(Tag<T>{})` finds one (by argument-dependent lookup,
// so each struct's schema is declared in its own namespace).
template <class T>
concept HasSchema = requires { { SchemaOf(Tag<T>{}) } -> std::same_as<const MapSchema<T>&>; };

template <class T>
struct Codec;

// Every codec also says whether its values are maps (kNested), which Check can skip.
template <>
struct Codec<double> {
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo& info, double* v) const {
    *v = ReadNumber(n, path, info.unit);
  }
  std::optional<Node> Write(const double& v, const FieldInfo&) const {
    return Node::Scalar(FormatNumber(v), false, {});
  }
  MaybeIssue Check(const double& v, const std::string& key, const FieldInfo& info) const {
    return CheckRange(v, info.range, info.unit, key);
  }
  std::string Type(const FieldInfo&) const { return "number"; }
  std::string Constraints(const FieldInfo& info) const { return RangeText(info.range, false); }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath&, size_t) const { return false; }
};

template <class I>
  requires(std::is_same_v<I, int> || std::is_same_v<I, long>)
struct Codec<I> {
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo& info, I* v) const {
    const long value = ReadInteger(n, path);
    if (const MaybeIssue issue = CheckRange(static_cast<double>(value), info.range, info.unit, path, true)) {
      Fail(n, path, issue->message);  // also keeps the value within I
    }
    *v = static_cast<I>(value);
  }
  std::optional<Node> Write(const I& v, const FieldInfo&) const {
    return Node::Scalar(std::to_string(v), false, {});
  }
  MaybeIssue Check(const I& v, const std::string& key, const FieldInfo& info) const {
    return CheckRange(static_cast<double>(v), info.range, info.unit, key, true);
  }
  std::string Type(const FieldInfo&) const { return "integer"; }
  std::string Constraints(const FieldInfo& info) const { return RangeText(info.range, true); }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath&, size_t) const { return false; }
};

template <>
struct Codec<bool> {
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo&, bool* v) const {
    *v = ReadBool(n, path);
  }
  std::optional<Node> Write(const bool& v, const FieldInfo&) const {
    return Node::Scalar(v ? "true" : "false", false, {});
  }
  MaybeIssue Check(const bool&, const std::string&, const FieldInfo&) const { return std::nullopt; }
  std::string Type(const FieldInfo&) const { return "boolean"; }
  std::string Constraints(const FieldInfo&) const { return {}; }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath&, size_t) const { return false; }
};

// Strings; with FieldInfo::path a file, made absolute when read (relative to the scene
// file's folder, or to the working directory for a command-line option).
std::string ReadPathString(const Node& n, const std::string& path);

template <>
struct Codec<std::string> {
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo& info, std::string* v) const {
    *v = info.path ? ReadPathString(n, path) : ReadString(n, path);
  }
  std::optional<Node> Write(const std::string& v, const FieldInfo& info) const {
    if (info.path && v.empty()) return std::nullopt;  // the project's own file
    return Node::Scalar(v, true, {});
  }
  MaybeIssue Check(const std::string&, const std::string&, const FieldInfo&) const {
    return std::nullopt;
  }
  std::string Type(const FieldInfo&) const { return "string"; }
  std::string Constraints(const FieldInfo&) const { return {}; }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath&, size_t) const { return false; }
};

// A free-form map the testbed does not interpret (a plug-in's params): kept as read, any
// keys, values and nesting; an empty value is an empty map. `--set` may reach below it.
template <>
struct Codec<Node> {
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo&, Node* v) const {
    if (n.IsNull()) {
      *v = Node::Map(n.source);
      return;
    }
    if (!n.IsMap()) Fail(n, path, "expected a map, found " + n.Describe());
    *v = n;
  }
  std::optional<Node> Write(const Node& v, const FieldInfo&) const { return v; }
  MaybeIssue Check(const Node&, const std::string&, const FieldInfo&) const { return std::nullopt; }
  std::string Type(const FieldInfo&) const { return "map"; }
  std::string Constraints(const FieldInfo&) const { return {}; }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath&, size_t) const { return true; }
};

// Fixed-length vectors of numbers: a sequence of exactly N.
template <int R, int O, int MR, int MC>
struct Codec<Eigen::Matrix<double, R, 1, O, MR, MC>> {
  using V = Eigen::Matrix<double, R, 1, O, MR, MC>;
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo& info, V* v) const {
    if (!n.IsSequence() || n.items.size() != static_cast<size_t>(R)) {
      Fail(n, path, "expected a sequence of " + std::to_string(R) + " numbers " + Shape(info) +
                        (info.unit.empty() ? "" : " (" + std::string(info.unit) + ")") +
                        ", found " + n.Describe());
    }
    for (int i = 0; i < R; ++i) {
      const std::string element = IndexKey(path, static_cast<size_t>(i));
      (*v)[i] = ReadNumber(n.items[static_cast<size_t>(i)], element,
                           ElementUnit(info.unit, static_cast<size_t>(i)));
    }
  }
  std::optional<Node> Write(const V& v, const FieldInfo&) const {
    Node seq = Node::Sequence({});
    for (int i = 0; i < R; ++i) seq.items.push_back(Node::Scalar(FormatNumber(v[i]), false, {}));
    return seq;
  }
  MaybeIssue Check(const V& v, const std::string& key, const FieldInfo& info) const {
    for (int i = 0; i < R; ++i) {
      const auto at = static_cast<size_t>(i);
      if (MaybeIssue issue = CheckRange(v[i], info.range, ElementUnit(info.unit, at), IndexKey(key, at))) {
        return issue;
      }
    }
    return std::nullopt;
  }
  std::string Type(const FieldInfo& info) const { return Shape(info); }
  std::string Constraints(const FieldInfo& info) const {
    const std::string r = RangeText(info.range, false);
    return r.empty() ? r : "each " + r;
  }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath& p, size_t at) const {
    return at + 1 == p.size() && p[at].is_index() && p[at].index < static_cast<size_t>(R);
  }

 private:
  static std::string Shape(const FieldInfo& info) {
    return info.shape.empty() ? std::to_string(R) + " numbers" : std::string(info.shape);
  }
};

template <NamedEnum E>
struct Codec<E> {
  static constexpr bool kNested = false;
  void Read(const Node& n, const std::string& path, const FieldInfo&, E* v) const {
    const auto& names = NamesOf(Tag<E>{});
    const std::vector<std::string> all = names.Names();
    const std::string what(names.what);
    if (!n.IsScalar()) {
      Fail(n, path, "expected a " + what + " (one of: " + Join(all) + "), found " + n.Describe());
    }
    if (const std::optional<E> found = names.Find(n.text)) {
      *v = *found;
      return;
    }
    Fail(n, path, "unknown " + what + " " + Quoted(n.text) + "; expected one of: " + Join(all) +
                      DidYouMean(n.text, all));
  }
  std::optional<Node> Write(const E& v, const FieldInfo&) const {
    return Node::Scalar(std::string(NamesOf(Tag<E>{}).Name(v)), false, {});
  }
  MaybeIssue Check(const E&, const std::string&, const FieldInfo&) const { return std::nullopt; }
  std::string Type(const FieldInfo&) const {
    std::string out;
    for (const std::string& name : NamesOf(Tag<E>{}).Names()) {
      out += (out.empty() ? "`" : " | `") + name + "`";
    }
    return out;
  }
  std::string Constraints(const FieldInfo&) const { return {}; }
  void Document(const std::string&, const FieldInfo&, DocTables*) const {}
  bool Declares(const KeyPath&, size_t) const { return false; }
};

template <class T>
struct MapCodec;

template <HasSchema T>
struct Codec<T> : MapCodec<T> {
  Codec() : MapCodec<T>{&SchemaOf(Tag<T>{})} {}
};

// An absent key leaves the optional empty, which the canonical writer omits.
template <class T>
struct Codec<std::optional<T>> {
  static constexpr bool kNested = Codec<T>::kNested;
  Codec<T> inner;
  void Read(const Node& n, const std::string& path, const FieldInfo& info, std::optional<T>* v) const {
    T value{};
    inner.Read(n, path, info, &value);
    *v = std::move(value);
  }
  std::optional<Node> Write(const std::optional<T>& v, const FieldInfo& info) const {
    if (!v) return std::nullopt;
    return inner.Write(*v, info);
  }
  MaybeIssue Check(const std::optional<T>& v, const std::string& key, const FieldInfo& info) const {
    return v ? inner.Check(*v, key, info) : std::nullopt;
  }
  std::string Type(const FieldInfo& info) const { return inner.Type(info); }
  std::string Constraints(const FieldInfo& info) const { return inner.Constraints(info); }
  void Document(const std::string& path, const FieldInfo& info, DocTables* t) const {
    inner.Document(path, info, t);
  }
  bool Declares(const KeyPath& p, size_t at) const { return inner.Declares(p, at); }
};

// A sequence of any length; an empty value is an empty sequence.
template <class T>
struct Codec<std::vector<T>> {
  static constexpr bool kNested = Codec<T>::kNested;
  Codec<T> element;
  void Read(const Node& n, const std::string& path, const FieldInfo& info, std::vector<T>* v) const {
    v->clear();
    if (n.IsNull()) return;
    if (!n.IsSequence()) {
      const std::string items = info.items.empty() ? "values" : std::string(info.items);
      Fail(n, path, "expected a sequence of " + items + ", found " + n.Describe());
    }
    for (size_t i = 0; i < n.items.size(); ++i) {
      T value{};
      element.Read(n.items[i], IndexKey(path, i), info, &value);
      v->push_back(std::move(value));
    }
  }
  std::optional<Node> Write(const std::vector<T>& v, const FieldInfo& info) const {
    Node seq = Node::Sequence({});
    for (const T& value : v) {
      if (std::optional<Node> n = element.Write(value, info)) seq.items.push_back(std::move(*n));
    }
    return seq;
  }
  MaybeIssue Check(const std::vector<T>& v, const std::string& key, const FieldInfo& info) const {
    for (size_t i = 0; i < v.size(); ++i) {
      if (MaybeIssue issue = element.Check(v[i], IndexKey(key, i), info)) return issue;
    }
    return std::nullopt;
  }
  std::string Type(const FieldInfo& info) const {
    const std::string each = element.Type(info);
    return "sequence of " + (each == "map" ? std::string("maps") : each);
  }
  std::string Constraints(const FieldInfo& info) const { return element.Constraints(info); }
  void Document(const std::string& path, const FieldInfo& info, DocTables* t) const {
    element.Document(path + "[]", info, t);
  }
  bool Declares(const KeyPath& p, size_t at) const {
    if (!p[at].is_index()) return false;
    return at + 1 == p.size() || element.Declares(p, at + 1);
  }
};

}  // namespace testbed::config
