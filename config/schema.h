// The scene schema's building blocks. Each configuration struct declares its YAML map once,
// in a MapSchema: per field the key, the C++ member it goes to, unit, bound, which variant
// uses it and a line of documentation (the default is the struct's own initialiser). The
// loader (ReadMap), the canonical writer (WriteMap), the bound checks of the validation
// functions (MapSchema::Check), `--unset` (Declares) and docs/scene-format.md (Document)
// all derive from these declarations.
//
// A std::variant member is declared with Variant(): a key names the alternative (its
// `kName`), whose own MapSchema (found as `SchemaOf(Tag<Alternative>{})`) says which keys
// it reads, from the same map or from a child map. A field can also be restricted to some
// values of an enumeration field of the same map (FieldInfo::when).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "config/codec.h"
#include "config/config_issue.h"
#include "config/doc_table.h"
#include "config/enum_names.h"
#include "config/field_info.h"
#include "config/key_path.h"
#include "config/node.h"
#include "config/scalars.h"
#include "config/scene_error.h"

namespace testbed::config {

// The keys a map may hold, given the variant choices its discriminators make.
struct KeySets {
  std::vector<std::string> active;
  std::vector<std::string> discriminators;  // the active keys that choose others
  std::vector<std::pair<std::string, std::string>> inactive;  // key, what excludes it
};

// Unknown keys ("did you mean ...?") and keys of another variant ("not used by ...") are
// SceneErrors at the key.
void CheckKeys(const Node& map, const std::string& path, const KeySets& keys);

// "missing required key 'x' in 'start' (hint)" at the map.
[[noreturn]] void FailMissing(const Node& map, const std::string& path, std::string_view key,
                              const std::string& hint);

// One-line YAML for a default in the docs: "[50, 50, 1, 1, 30]", "true".
std::string FlowText(const Node& node);

// ---------------------------------------------------------------------------------------
// MapSchema: the declaration of one struct (or variant) as a YAML map.

template <class S>
class MapSchema {
 public:
  template <class T>
  using Getter = std::function<T&(S&)>;

  template <class T>
  MapSchema& Field(std::string_view key, T S::*member, FieldInfo info = {}) {
    return Field<T>(key, Getter<T>([member](S& s) -> T& { return s.*member; }), std::move(info));
  }
  template <class T>
  MapSchema& Field(std::string_view key, Getter<T> get, FieldInfo info = {}) {
    return Add(std::make_shared<FieldEntry<T, Codec<T>>>(key, std::move(get), std::move(info), Codec<T>{}));
  }
  // A member read as a map by an explicitly given schema (for types such as Eigen vectors
  // that are sequences elsewhere).
  template <class T>
  MapSchema& Map(std::string_view key, T S::*member, const MapSchema<T>& schema, FieldInfo info = {}) {
    return Map<T>(key, Getter<T>([member](S& s) -> T& { return s.*member; }), schema, std::move(info));
  }
  template <class T>
  MapSchema& Map(std::string_view key, Getter<T> get, const MapSchema<T>& schema, FieldInfo info = {}) {
    return Add(std::make_shared<FieldEntry<T, MapCodec<T>>>(key, std::move(get), std::move(info), MapCodec<T>{&schema}));
  }
  template <class V>
  MapSchema& Variant(std::string_view key, V S::*member, VariantInfo info) {
    return Variant<V>(key, Getter<V>([member](S& s) -> V& { return s.*member; }), info);
  }
  template <class V>
  MapSchema& Variant(std::string_view key, Getter<V> get, VariantInfo info) {
    return Add(std::make_shared<VariantEntry<V>>(key, std::move(get), info));
  }

  // The keys `map` may hold (reads the discriminators, so their errors come first).
  void Collect(const Node& map, const std::string& path, KeySets* keys) const {
    S probe = defaults_;
    for (const auto& e : entries_) {
      if (IsDiscriminator(e->key)) e->Read(map, path, &probe);
    }
    for (const auto& e : entries_) e->Collect(map, path, probe, *this, keys);
  }
  // Every key any choice could use, all marked as excluded by `excluded_by`.
  void CollectAll(const std::string& excluded_by, KeySets* keys) const {
    for (const auto& e : entries_) e->CollectAll(excluded_by, keys);
  }
  // Reads every field present (keys already checked); absent ones keep *out's values.
  void ReadFields(const Node& map, const std::string& path, S* out) const {
    for (const auto& e : entries_) e->Read(map, path, out);
  }
  void WriteFields(const S& s, Node* map) const {
    for (const auto& e : entries_) {
      if (e->Active(s, *this)) e->Write(s, defaults_, map);
    }
  }
  // The first value outside its declared range; keys relative to this map. With
  // nested = false the maps below are skipped (their own validation checks them).
  MaybeIssue Check(const S& s, bool nested = true) const {
    for (const auto& e : entries_) {
      if (!e->Active(s, *this)) continue;
      if (MaybeIssue issue = e->Check(s, nested)) return issue;
    }
    return std::nullopt;
  }
  // The declared bound of one field (by key) on s, e.g. a plant's own check of its step.
  MaybeIssue CheckKey(std::string_view key, const S& s) const {
    for (const auto& e : entries_) {
      if (e->key == key) return e->Check(s, true);
    }
    return std::nullopt;
  }
  // Appends this map's table (at `path`) and its children's to `tables`.
  void Document(const std::string& path, const std::string& variant, DocTables* tables) const {
    tables->push_back({path, variant, {}});
    const size_t mine = tables->size() - 1;  // an index: children append tables
    for (const auto& e : entries_) e->Document(path, defaults_, mine, tables);
  }
  // Whether segments [at, end) of `p` name a key this map (or a map below it) declares.
  bool Declares(const KeyPath& p, size_t at) const {
    if (at == p.size()) return true;
    if (p[at].is_index()) return false;
    for (const auto& e : entries_) {
      if (e->Declares(p, at)) return true;
    }
    return false;
  }
  std::vector<std::string> AllKeys() const {
    KeySets keys;
    CollectAll("", &keys);
    std::vector<std::string> out;
    for (const auto& [key, excluded] : keys.inactive) out.push_back(key);
    return out;
  }

 private:
  class Entry {
   public:
    explicit Entry(std::string_view name) : key(name) {}
    virtual ~Entry() = default;
    const std::string key;

    // Enumeration fields: the name of the value (for `when`), and the enumeration's noun.
    virtual std::string Text(const S&) const { return {}; }
    virtual std::string Noun() const { return {}; }
    virtual bool Active(const S&, const MapSchema&) const { return true; }
    virtual std::string_view WhenKey() const { return {}; }
    virtual void Collect(const Node& map, const std::string& path, const S& probe,
                         const MapSchema& self, KeySets* keys) const = 0;
    virtual void CollectAll(const std::string& excluded_by, KeySets* keys) const = 0;
    virtual void Read(const Node& map, const std::string& path, S* out) const = 0;
    virtual void Write(const S& s, const S& defaults, Node* map) const = 0;
    virtual MaybeIssue Check(const S& s, bool nested) const = 0;
    // Appends this key's row to (*tables)[table], then any tables of the maps below it.
    virtual void Document(const std::string& path, const S& defaults, size_t table,
                          DocTables* tables) const = 0;
    virtual bool Declares(const KeyPath& p, size_t at) const = 0;
  };

  template <class T, class C>
  class FieldEntry final : public Entry {
   public:
    FieldEntry(std::string_view name, Getter<T> get, FieldInfo info, C codec)
        : Entry(name), get_(std::move(get)), info_(std::move(info)), codec_(std::move(codec)) {}

    std::string Text(const S& s) const override {
      if constexpr (NamedEnum<T>) return std::string(NamesOf(Tag<T>{}).Name(Value(s)));
      return {};
    }
    std::string Noun() const override {
      if constexpr (NamedEnum<T>) return std::string(NamesOf(Tag<T>{}).what);
      return {};
    }
    std::string_view WhenKey() const override { return info_.when_key; }
    bool Active(const S& s, const MapSchema& self) const override {
      if (info_.when_key.empty()) return true;
      const std::string current = self.TextOf(info_.when_key, s);
      for (std::string_view w : info_.when) {
        if (w == current) return true;
      }
      return false;
    }
    void Collect(const Node&, const std::string&, const S& probe, const MapSchema& self,
                 KeySets* keys) const override {
      if (Active(probe, self)) {
        keys->active.push_back(this->key);
        if (self.IsDiscriminator(this->key)) keys->discriminators.push_back(this->key);
      } else {
        keys->inactive.emplace_back(this->key, self.NounOf(info_.when_key) + " '" +
                                                   self.TextOf(info_.when_key, probe) + "'");
      }
    }
    void CollectAll(const std::string& excluded_by, KeySets* keys) const override {
      keys->inactive.emplace_back(this->key, excluded_by);
    }
    void Read(const Node& map, const std::string& path, S* out) const override {
      const Node::Entry* e = map.FindEntry(this->key);
      if (!e) {
        if (info_.required) FailMissing(map, path, this->key, Hint());
        return;
      }
      codec_.Read(e->value, ChildKey(path, this->key), info_, &get_(*out));
    }
    void Write(const S& s, const S& defaults, Node* map) const override {
      if (std::optional<Node> n = codec_.Write(Value(s), info_)) {
        if (info_.omit_default && SameValue(n, codec_.Write(Value(defaults), info_))) return;
        map->entries.push_back({this->key, {}, std::move(*n)});
      }
    }
    MaybeIssue Check(const S& s, bool nested) const override {
      if (!nested && C::kNested) return std::nullopt;
      return codec_.Check(Value(s), this->key, info_);
    }
    void Document(const std::string& path, const S& defaults, size_t table,
                  DocTables* tables) const override {
      DocRow row{this->key, codec_.Type(info_), std::string(info_.unit), "", ""};
      if (!info_.default_doc.empty()) {
        row.default_text = std::string(info_.default_doc);
      } else if (info_.required) {
        row.default_text = "**required**";
      } else if (const std::optional<Node> n = codec_.Write(Value(defaults), info_)) {
        if (!n->IsMap()) row.default_text = "`" + FlowText(*n) + "`";
      } else {
        row.default_text = "—";
      }
      std::string constraints = codec_.Constraints(info_);
      if (!info_.doc.empty()) constraints += (constraints.empty() ? "" : "; ") + std::string(info_.doc);
      if (!info_.when_key.empty()) {
        std::string with;
        for (std::string_view w : info_.when) with += (with.empty() ? "`" : "`, `") + std::string(w);
        constraints += (constraints.empty() ? "" : "; ") + std::string("only with `") +
                       std::string(info_.when_key) + "` " + with + "`";
      }
      row.constraints = constraints;
      (*tables)[table].rows.push_back(row);
      codec_.Document(ChildKey(path, this->key), info_, tables);
    }
    bool Declares(const KeyPath& p, size_t at) const override {
      if (p[at].key != this->key) return false;
      return at + 1 == p.size() || codec_.Declares(p, at + 1);
    }

   private:
    const T& Value(const S& s) const { return get_(const_cast<S&>(s)); }  // getters only read
    std::string Hint() const {
      const std::string shape = info_.shape.empty() ? "" : std::string(info_.shape) + " ";
      return shape + std::string(info_.doc) + (info_.unit.empty() ? "" : ", " + std::string(info_.unit));
    }
    Getter<T> get_;
    FieldInfo info_;
    C codec_;
  };

  template <class V>
  class VariantEntry final : public Entry {
   public:
    VariantEntry(std::string_view name, Getter<V> get, VariantInfo info)
        : Entry(name), get_(std::move(get)), info_(info),
          alts_(MakeAlternatives(std::make_index_sequence<std::variant_size_v<V>>{})) {}

    void Collect(const Node& map, const std::string& path, const S&, const MapSchema&,
                 KeySets* keys) const override {
      keys->active.push_back(this->key);
      keys->discriminators.push_back(this->key);
      const size_t chosen = Select(map, path);
      if (!info_.fields_in.empty()) {
        keys->active.emplace_back(info_.fields_in);
        return;
      }
      alts_[chosen].collect(map, path, keys);
      for (size_t i = 0; i < alts_.size(); ++i) {
        if (i != chosen) alts_[i].collect_all(Excluded(chosen), keys);
      }
    }
    void CollectAll(const std::string& excluded_by, KeySets* keys) const override {
      keys->inactive.emplace_back(this->key, excluded_by);
      if (!info_.fields_in.empty()) {
        keys->inactive.emplace_back(info_.fields_in, excluded_by);
        return;
      }
      for (const Alternative& a : alts_) a.collect_all(excluded_by, keys);
    }
    void Read(const Node& map, const std::string& path, S* out) const override {
      const size_t chosen = Select(map, path);
      V& v = get_(*out);
      if (v.index() != chosen) alts_[chosen].emplace(&v);
      if (info_.fields_in.empty()) {
        alts_[chosen].read_fields(map, path, &v);
        return;
      }
      const Node::Entry* child = map.FindEntry(info_.fields_in);
      if (!child) return;
      const std::string child_path = ChildKey(path, info_.fields_in);
      KeySets keys;
      const Node empty = Node::Map(child->value.source);
      const Node& fields = child->value.IsMap() ? child->value : empty;
      alts_[chosen].collect(fields, child_path, &keys);
      if (!child->value.IsNull() && !child->value.IsMap()) {
        Fail(child->value, child_path, "expected a map of keys (" + Join(keys.active) +
                                           "), found " + child->value.Describe());
      }
      for (size_t i = 0; i < alts_.size(); ++i) {
        if (i != chosen) alts_[i].collect_all(Excluded(chosen), &keys);
      }
      CheckKeys(fields, child_path, keys);
      alts_[chosen].read_fields(fields, child_path, &v);
    }
    void Write(const S& s, const S&, Node* map) const override {
      const V& v = Value(s);
      const Alternative& a = alts_[v.index()];
      map->entries.push_back({this->key, {}, Node::Scalar(std::string(a.name), false, {})});
      if (info_.fields_in.empty()) {
        a.write_fields(v, map);
        return;
      }
      Node fields = Node::Map({});
      a.write_fields(v, &fields);
      if (!fields.entries.empty()) map->entries.push_back({std::string(info_.fields_in), {}, std::move(fields)});
    }
    MaybeIssue Check(const S& s, bool nested) const override {
      if (!nested && !info_.fields_in.empty()) return std::nullopt;
      const V& v = Value(s);
      return Prefixed(info_.fields_in, alts_[v.index()].check(v));
    }
    void Document(const std::string& path, const S& defaults, size_t table,
                  DocTables* tables) const override {
      std::string names;
      for (const Alternative& a : alts_) names += (names.empty() ? "`" : " | `") + std::string(a.name) + "`";
      const std::string default_text =
          info_.required ? "**required**" : "`" + std::string(alts_[Value(defaults).index()].name) + "`";
      (*tables)[table].rows.push_back({this->key, names, "", default_text, std::string(info_.doc)});
      if (!info_.fields_in.empty()) {
        (*tables)[table].rows.push_back({std::string(info_.fields_in), "map", "", "",
                               "the keys of the chosen `" + this->key + "`, below"});
      }
      const std::string where = info_.fields_in.empty() ? path : ChildKey(path, info_.fields_in);
      for (const Alternative& a : alts_) a.document(where, this->key + ": " + std::string(a.name), tables);
    }
    bool Declares(const KeyPath& p, size_t at) const override {
      if (p[at].key == this->key) return at + 1 == p.size();
      if (!info_.fields_in.empty()) {
        if (p[at].key != info_.fields_in) return false;
        if (at + 1 == p.size()) return true;
        for (const Alternative& a : alts_) {
          if (a.declares(p, at + 1)) return true;
        }
        return false;
      }
      for (const Alternative& a : alts_) {
        if (a.declares(p, at)) return true;
      }
      return false;
    }

   private:
    // One alternative's schema, with its type erased.
    struct Alternative {
      std::string_view name;
      std::function<void(V*)> emplace;
      std::function<void(const Node&, const std::string&, KeySets*)> collect;
      std::function<void(const std::string&, KeySets*)> collect_all;
      std::function<void(const Node&, const std::string&, V*)> read_fields;
      std::function<void(const V&, Node*)> write_fields;
      std::function<MaybeIssue(const V&)> check;
      std::function<void(const std::string&, const std::string&, DocTables*)> document;
      std::function<bool(const KeyPath&, size_t)> declares;
    };

    template <size_t I>
    static Alternative MakeAlternative() {
      using A = std::variant_alternative_t<I, V>;
      const MapSchema<A>* schema = &SchemaOf(Tag<A>{});
      Alternative a;
      a.name = A::kName;
      a.emplace = [](V* v) { v->template emplace<I>(); };
      a.collect = [schema](const Node& m, const std::string& p, KeySets* k) { schema->Collect(m, p, k); };
      a.collect_all = [schema](const std::string& x, KeySets* k) { schema->CollectAll(x, k); };
      a.read_fields = [schema](const Node& m, const std::string& p, V* v) {
        schema->ReadFields(m, p, &std::get<I>(*v));
      };
      a.write_fields = [schema](const V& v, Node* m) { schema->WriteFields(std::get<I>(v), m); };
      a.check = [schema](const V& v) { return schema->Check(std::get<I>(v)); };
      a.document = [schema](const std::string& p, const std::string& variant, DocTables* t) {
        schema->Document(p, variant, t);
      };
      a.declares = [schema](const KeyPath& p, size_t at) { return schema->Declares(p, at); };
      return a;
    }
    template <size_t... I>
    static std::vector<Alternative> MakeAlternatives(std::index_sequence<I...>) {
      return {MakeAlternative<I>()...};
    }

    // The alternative the map names (errors for a bad name), or the default one.
    size_t Select(const Node& map, const std::string& path) const {
      std::vector<std::string> names;
      for (const Alternative& a : alts_) names.emplace_back(a.name);
      const Node::Entry* e = map.FindEntry(this->key);
      if (!e) {
        if (info_.required) FailMissing(map, path, this->key, "one of " + Join(names));
        return V{}.index();
      }
      const std::string key_path = ChildKey(path, this->key);
      const std::string what(info_.what);
      if (!e->value.IsScalar()) {
        Fail(e->value, key_path, "expected a " + what + " (one of: " + Join(names) + "), found " +
                                     e->value.Describe());
      }
      for (size_t i = 0; i < alts_.size(); ++i) {
        if (alts_[i].name == e->value.text) return i;
      }
      Fail(e->value, key_path, "unknown " + what + " " + Quoted(e->value.text) + "; expected one of: " +
                                   Join(names) + DidYouMean(e->value.text, names));
    }
    std::string Excluded(size_t chosen) const {
      return std::string(info_.what) + " '" + std::string(alts_[chosen].name) + "'";
    }
    const V& Value(const S& s) const { return get_(const_cast<S&>(s)); }  // getters only read

    Getter<V> get_;
    VariantInfo info_;
    std::vector<Alternative> alts_;
  };

  MapSchema& Add(std::shared_ptr<const Entry> entry) {
    entries_.push_back(std::move(entry));
    return *this;
  }
  // A field that another field's `when` refers to.
  bool IsDiscriminator(const std::string& key) const {
    for (const auto& e : entries_) {
      if (e->WhenKey() == key) return true;
    }
    return false;
  }
  std::string TextOf(std::string_view key, const S& s) const {
    for (const auto& e : entries_) {
      if (e->key == key) return e->Text(s);
    }
    return {};
  }
  std::string NounOf(std::string_view key) const {
    for (const auto& e : entries_) {
      if (e->key == key) return e->Noun();
    }
    return std::string(key);
  }

  S defaults_{};
  std::vector<std::shared_ptr<const Entry>> entries_;
};

// An explicitly given schema as a codec (what Codec<T> is for a T with SchemaOf).
template <class T>
struct MapCodec {
  static constexpr bool kNested = true;
  const MapSchema<T>* schema;

  void Read(const Node& n, const std::string& path, const FieldInfo&, T* v) const;
  std::optional<Node> Write(const T& v, const FieldInfo&) const {
    Node map = Node::Map({});
    schema->WriteFields(v, &map);
    return map;
  }
  MaybeIssue Check(const T& v, const std::string& key, const FieldInfo&) const {
    return Prefixed(key, schema->Check(v));
  }
  std::string Type(const FieldInfo& info) const {
    return info.scalar_key.empty() ? "map" : "map or scalar";
  }
  std::string Constraints(const FieldInfo& info) const {
    if (info.scalar_key.empty()) return {};
    return "a scalar `v` stands for `{" + std::string(info.scalar_key) + ": v}`";
  }
  void Document(const std::string& path, const FieldInfo&, DocTables* t) const {
    schema->Document(path, "", t);
  }
  bool Declares(const KeyPath& p, size_t at) const { return schema->Declares(p, at); }
};

// Reads a map value: checks its keys against the schema, then reads its fields into *out
// (absent keys keep *out's values). An empty value reads as an empty map.
template <class T>
void ReadMap(const MapSchema<T>& schema, const Node& node, const std::string& path, T* out) {
  const Node empty = Node::Map(node.source);
  const Node& map = node.IsMap() ? node : empty;
  KeySets keys;
  schema.Collect(map, path, &keys);
  if (!node.IsNull() && !node.IsMap()) {
    Fail(node, path, "expected a map of keys (" + Join(keys.active) + "), found " + node.Describe());
  }
  CheckKeys(map, path, keys);
  schema.ReadFields(map, path, out);
}

template <class T>
void MapCodec<T>::Read(const Node& n, const std::string& path, const FieldInfo& info, T* v) const {
  if (!info.scalar_key.empty() && n.IsScalar()) {
    Node map = Node::Map(n.source);
    map.entries.push_back({std::string(info.scalar_key), n.source, n});
    try {
      ReadMap(*schema, map, path, v);
    } catch (const SceneError& e) {  // blamed on the key the user wrote, not on the implied one
      throw SceneError(n.source, path,
                       e.message() + " (a scalar here stands for {" + std::string(info.scalar_key) + ": ...})");
    }
    return;
  }
  ReadMap(*schema, n, path, v);
}

// The canonical map of a value: every key the schema declares for it, in declaration order.
template <class T>
Node WriteMap(const MapSchema<T>& schema, const T& value) {
  Node map = Node::Map({});
  schema.WriteFields(value, &map);
  return map;
}

}  // namespace testbed::config
