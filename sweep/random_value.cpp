#include "sweep/random_value.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

#include "config/config_issue.h"
#include "config/range.h"
#include "config/scalars.h"
#include "math/random_variates.h"

namespace testbed::sweep {

using config::Node;

struct RandomValue::Impl {
  enum class Kind { kFixed, kUniform, kNormal, kInteger, kChoice, kRepeat, kMap, kSequence };
  Kind kind = Kind::kFixed;
  Node node;                  // kFixed: the value; otherwise where it was written
  double low = 0.0, high = 0.0;   // uniform bounds; normal mean and standard deviation
  std::optional<std::array<double, 2>> clip;  // normal: clamped into [lo, hi]
  std::int64_t first = 0, last = 0;           // integer bounds, both included
  std::vector<std::string> names;             // choice: option names ("" = unnamed); map: keys
  std::vector<config::Source> key_sources;    // map: where each key was written
  bool scalar_options = false;                // choice: every option a plain scalar
  std::vector<std::shared_ptr<const Impl>> children;  // options, map values, items, repeat {count, item}
  int id = -1;                                // a distribution's number in its value (Pin)
  int first_id = 0, end_id = 0;               // the numbers of the distributions in it, itself included
  std::string path;                           // its key path in the sweep file
};

namespace {

using Impl = RandomValue::Impl;
using Kind = Impl::Kind;

constexpr std::array<std::string_view, 5> kDistributions = {"uniform", "normal", "integer", "choice", "repeat"};
constexpr std::int64_t kMaxRepeat = 10000;  // the scene format's obstacle limit

// Numbers the distributions in the order they are parsed.
struct ParseContext {
  int next_id = 0;
};

std::shared_ptr<const Impl> ParseImpl(const Node& node, const std::string& path, ParseContext* context);
std::shared_ptr<Impl> ParseBody(const Node& node, const std::string& path, ParseContext* context);

bool IsRandom(const Impl& v) { return v.kind != Kind::kFixed; }

// [low, high] with low ≤ high, both finite.
std::array<double, 2> ReadBounds(const Node& n, const std::string& path) {
  if (!n.IsSequence() || n.items.size() != 2) {
    config::Fail(n, path, "expected [low, high], found " + n.Describe());
  }
  const double lo = config::ReadNumber(n.items[0], config::IndexKey(path, 0), "");
  const double hi = config::ReadNumber(n.items[1], config::IndexKey(path, 1), "");
  if (!(lo <= hi)) {
    config::Fail(n, path, "low " + config::MessageNumber(lo) + " is above high " + config::MessageNumber(hi));
  }
  return {lo, hi};
}

void ParseUniform(const Node& n, const std::string& path, Impl* v) {
  const auto [lo, hi] = ReadBounds(n, path);
  v->low = lo;
  v->high = hi;
}

void ParseNormal(const Node& n, const std::string& path, Impl* v) {
  if (!n.IsMap()) config::Fail(n, path, "expected {mean: M, std: S, clip: [low, high]}, found " + n.Describe());
  const Node* mean = n.Find("mean");
  const Node* std = n.Find("std");
  if (!mean || !std) config::Fail(n, path, "a normal distribution needs 'mean' and 'std' (and may have 'clip')");
  for (const Node::Entry& e : n.entries) {
    if (e.key != "mean" && e.key != "std" && e.key != "clip") {
      config::Fail(e.key_source, config::ChildKey(path, e.key),
                   "unknown key '" + e.key + "' (a normal distribution has mean, std, clip)");
    }
  }
  v->low = config::ReadNumber(*mean, config::ChildKey(path, "mean"), "");
  v->high = config::ReadNumber(*std, config::ChildKey(path, "std"), "");
  if (v->high < 0) config::Fail(*std, config::ChildKey(path, "std"), "a standard deviation cannot be negative");
  if (const Node* clip = n.Find("clip")) v->clip = ReadBounds(*clip, config::ChildKey(path, "clip"));
}

void ParseInteger(const Node& n, const std::string& path, Impl* v) {
  if (!n.IsSequence() || n.items.size() != 2) config::Fail(n, path, "expected [low, high], found " + n.Describe());
  v->first = config::ReadInteger(n.items[0], config::IndexKey(path, 0));
  v->last = config::ReadInteger(n.items[1], config::IndexKey(path, 1));
  if (v->first > v->last) {
    config::Fail(n, path, "low " + std::to_string(v->first) + " is above high " + std::to_string(v->last));
  }
}

std::vector<std::string> ColumnsOf(const Impl& v, const std::string& key);

void ParseChoice(const Node& n, const std::string& path, Impl* v, ParseContext* context) {
  if (n.IsSequence()) {
    for (size_t i = 0; i < n.items.size(); ++i) {
      v->children.push_back(ParseImpl(n.items[i], config::IndexKey(path, i), context));
      v->names.emplace_back();
    }
  } else if (n.IsMap()) {
    for (const Node::Entry& e : n.entries) {
      v->children.push_back(ParseImpl(e.value, config::ChildKey(path, e.key), context));
      v->names.push_back(e.key);
    }
  } else {
    config::Fail(n, path, "expected a list of options or a map of named options, found " + n.Describe());
  }
  if (v->children.empty()) config::Fail(n, path, "a choice needs at least one option");
  v->scalar_options = n.IsSequence() && std::all_of(n.items.begin(), n.items.end(), [](const Node& o) {
                        return o.IsScalar();
                      });
  for (const auto& option : v->children) {
    if (!IsRandom(*option)) continue;
    const std::vector<std::string> columns = ColumnsOf(*option, "");
    if (std::find(columns.begin(), columns.end(), "") != columns.end()) {
      config::Fail(n, path, "an option of a choice cannot itself be drawn whole; list the values it chooses from");
    }
  }
}

std::int64_t MaxCountOf(const Impl& count) {
  switch (count.kind) {
    case Kind::kFixed: return std::stoll(count.node.text);
    case Kind::kInteger: return count.last;
    case Kind::kChoice: {
      std::int64_t most = 0;
      for (const auto& o : count.children) most = std::max(most, MaxCountOf(*o));
      return most;
    }
    default: return 0;
  }
}

// A count: a whole number in [0, kMaxRepeat], fixed, drawn as an integer, or chosen.
void CheckCount(const Impl& count, const std::string& path) {
  const auto check = [&path, &count](std::int64_t k) {
    if (k < 0 || k > kMaxRepeat) {
      config::Fail(count.node, path, "a count must lie in [0, " + std::to_string(kMaxRepeat) + "], found " +
                                         std::to_string(k));
    }
  };
  switch (count.kind) {
    case Kind::kFixed: check(config::ReadInteger(count.node, path)); break;
    case Kind::kInteger: check(count.first); check(count.last); break;
    case Kind::kChoice:
      for (const auto& o : count.children) CheckCount(*o, path);
      break;
    default: config::Fail(count.node, path, "a count is a whole number, {integer: [low, high]} or {choice: [...]}");
  }
}

// The most items a value's repeats can make: a repeat's largest count times its item's
// (1 for a value without a repeat; the largest of a map's, a sequence's or a choice's
// children, since each is a list of its own).
std::int64_t ItemsBound(const Impl& v) {
  if (v.kind == Kind::kRepeat) return MaxCountOf(*v.children[0]) * ItemsBound(*v.children[1]);
  std::int64_t most = 1;
  for (const auto& c : v.children) most = std::max(most, ItemsBound(*c));
  return most;
}

void ParseRepeat(const Node& n, const std::string& path, Impl* v, ParseContext* context) {
  if (!n.IsMap() || !n.Find("count") || !n.Find("item") || n.entries.size() != 2) {
    config::Fail(n, path, "expected {count: N, item: VALUE} (N fixed, {integer: [low, high]} or {choice: [...]})");
  }
  auto count = ParseImpl(*n.Find("count"), config::ChildKey(path, "count"), context);
  CheckCount(*count, config::ChildKey(path, "count"));
  v->children = {count, ParseImpl(*n.Find("item"), config::ChildKey(path, "item"), context)};
  // Repeats inside repeats multiply (100 x 10,000 would be a million obstacles).
  const std::int64_t items = MaxCountOf(*count) * ItemsBound(*v->children[1]);
  if (items > kMaxRepeat) {
    config::Fail(n, path, "makes up to " + std::to_string(items) + " items (its counts multiplied); at most " +
                              std::to_string(kMaxRepeat) + ", the scene format's obstacle limit");
  }
}

std::shared_ptr<const Impl> ParseImpl(const Node& node, const std::string& path, ParseContext* context) {
  std::shared_ptr<Impl> v = ParseBody(node, path, context);
  v->end_id = context->next_id;
  return v;
}

std::shared_ptr<Impl> ParseBody(const Node& node, const std::string& path, ParseContext* context) {
  auto v = std::make_shared<Impl>();
  v->node = node;
  v->path = path;
  v->first_id = context->next_id;
  if (node.IsMap() && node.entries.size() == 1 &&
      std::find(kDistributions.begin(), kDistributions.end(), node.entries[0].key) != kDistributions.end()) {
    const Node::Entry& e = node.entries[0];
    const std::string sub = config::ChildKey(path, e.key);
    v->path = sub;
    if (e.key != "repeat") v->id = context->next_id++;
    if (e.key == "uniform") v->kind = Kind::kUniform, ParseUniform(e.value, sub, v.get());
    if (e.key == "normal") v->kind = Kind::kNormal, ParseNormal(e.value, sub, v.get());
    if (e.key == "integer") v->kind = Kind::kInteger, ParseInteger(e.value, sub, v.get());
    if (e.key == "choice") v->kind = Kind::kChoice, ParseChoice(e.value, sub, v.get(), context);
    if (e.key == "repeat") v->kind = Kind::kRepeat, ParseRepeat(e.value, sub, v.get(), context);
    return v;
  }
  if (node.IsMap()) {
    for (const Node::Entry& e : node.entries) {
      v->children.push_back(ParseImpl(e.value, config::ChildKey(path, e.key), context));
      v->names.push_back(e.key);
      v->key_sources.push_back(e.key_source);
    }
    v->kind = Kind::kMap;
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.items.size(); ++i) {
      v->children.push_back(ParseImpl(node.items[i], config::IndexKey(path, i), context));
    }
    v->kind = Kind::kSequence;
  }
  if (std::none_of(v->children.begin(), v->children.end(), [](const auto& c) { return IsRandom(*c); })) {
    v->kind = Kind::kFixed;  // nothing drawn below: copy it whole
    v->children.clear();
    v->names.clear();
    v->key_sources.clear();
  }
  return v;
}

void AppendUnique(const std::vector<std::string>& more, std::vector<std::string>* out) {
  for (const std::string& c : more) {
    if (std::find(out->begin(), out->end(), c) == out->end()) out->push_back(c);
  }
}

std::string Child(const std::string& key, const Impl& parent, size_t i) {
  return parent.kind == Kind::kMap ? config::ChildKey(key, parent.names[i]) : config::IndexKey(key, i);
}

std::vector<std::string> ColumnsOf(const Impl& v, const std::string& key) {
  std::vector<std::string> out;
  switch (v.kind) {
    case Kind::kFixed: break;
    case Kind::kUniform:
    case Kind::kNormal:
    case Kind::kInteger: out.push_back(key); break;
    case Kind::kChoice:
      out.push_back(key);
      for (const auto& o : v.children) AppendUnique(ColumnsOf(*o, key), &out);
      break;
    case Kind::kRepeat: {
      out = ColumnsOf(*v.children[0], config::ChildKey(key, "count"));
      const std::int64_t most = MaxCountOf(*v.children[0]);
      for (std::int64_t k = 0; k < most; ++k) {
        AppendUnique(ColumnsOf(*v.children[1], config::IndexKey(key, static_cast<size_t>(k))), &out);
      }
      break;
    }
    case Kind::kMap:
    case Kind::kSequence:
      for (size_t i = 0; i < v.children.size(); ++i) AppendUnique(ColumnsOf(*v.children[i], Child(key, v, i)), &out);
      break;
  }
  return out;
}

Node NumberNode(double x, const Impl& v) { return Node::Scalar(config::FormatNumber(x), false, v.node.source); }

int VariantsOf(const Impl& v) {
  switch (v.kind) {
    case Kind::kUniform:
    case Kind::kInteger: return 2;
    case Kind::kNormal: return v.clip ? 2 : 1;
    case Kind::kChoice: return static_cast<int>(v.children.size());
    default: return 0;
  }
}

// Every distribution below `v`, in the order of their numbers.
void Distributions(const Impl& v, std::vector<const Impl*>* out) {
  if (v.id >= 0) {
    if (out->size() <= static_cast<size_t>(v.id)) out->resize(static_cast<size_t>(v.id) + 1, nullptr);
    (*out)[static_cast<size_t>(v.id)] = &v;
  }
  for (const auto& c : v.children) Distributions(*c, out);
}

// Whether the pinned distribution lies in `v`: a choice then takes the option holding it
// and a repeat makes at least one item, so that the pin is drawn.
bool Holds(const Impl& v, const RandomValue::Pin* pin) {
  return pin && v.first_id <= pin->distribution && pin->distribution < v.end_id;
}

Node DrawImpl(const Impl& v, math::CounterRng* rng, const std::string& key, const CellSink& cells,
              const RandomValue::Pin* pin) {
  const bool pinned = pin && pin->distribution == v.id;
  const bool high = pinned && pin->variant == 1;
  switch (v.kind) {
    case Kind::kFixed: return v.node;
    case Kind::kUniform: {
      const double x = pinned ? (high ? v.high : v.low) : math::UniformReal(rng, v.low, v.high);
      cells(key, config::FormatNumber(x));
      return NumberNode(x, v);
    }
    case Kind::kNormal: {
      double x = pinned ? (v.clip ? (*v.clip)[high ? 1 : 0] : v.low) : math::Normal(rng, v.low, v.high);
      if (v.clip) x = std::clamp(x, (*v.clip)[0], (*v.clip)[1]);
      cells(key, config::FormatNumber(x));
      return NumberNode(x, v);
    }
    case Kind::kInteger: {
      const std::int64_t n = pinned ? (high ? v.last : v.first) : math::UniformInteger(rng, v.first, v.last);
      const std::string text = std::to_string(n);
      cells(key, text);
      return Node::Scalar(text, false, v.node.source);
    }
    case Kind::kChoice: {
      auto k = pinned ? static_cast<size_t>(pin->variant)
                      : static_cast<size_t>(math::UniformInteger(rng, 0, static_cast<std::int64_t>(v.children.size()) - 1));
      for (size_t o = 0; o < v.children.size() && !pinned && Holds(v, pin); ++o) {
        if (Holds(*v.children[o], pin)) k = o;
      }
      const Impl& option = *v.children[k];
      cells(key, !v.names[k].empty() ? v.names[k] : v.scalar_options ? option.node.text : std::to_string(k));
      return DrawImpl(option, rng, key, cells, pin);
    }
    case Kind::kRepeat: {
      const Node count = DrawImpl(*v.children[0], rng, config::ChildKey(key, "count"), cells, pin);
      Node list = Node::Sequence(v.node.source);
      long n = std::stol(count.text);
      if (n == 0 && Holds(*v.children[1], pin) && MaxCountOf(*v.children[0]) > 0) n = 1;
      for (long k = 0; k < n; ++k) {
        list.items.push_back(DrawImpl(*v.children[1], rng, config::IndexKey(key, static_cast<size_t>(k)), cells, pin));
      }
      return list;
    }
    case Kind::kMap: {
      Node map = Node::Map(v.node.source);
      for (size_t i = 0; i < v.children.size(); ++i) {
        map.entries.push_back({v.names[i], v.key_sources[i], DrawImpl(*v.children[i], rng, Child(key, v, i), cells, pin)});
      }
      return map;
    }
    case Kind::kSequence: {
      Node seq = Node::Sequence(v.node.source);
      for (size_t i = 0; i < v.children.size(); ++i) {
        seq.items.push_back(DrawImpl(*v.children[i], rng, Child(key, v, i), cells, pin));
      }
      return seq;
    }
  }
  return v.node;
}

// Distribution `id` of the value rooted at `v`.
const Impl& DistributionOf(const Impl& v, int id) {
  std::vector<const Impl*> all;
  Distributions(v, &all);
  return *all.at(static_cast<size_t>(id));
}

}  // namespace

RandomValue RandomValue::Parse(const Node& node, const std::string& path) {
  ParseContext context;
  return RandomValue(ParseImpl(node, path, &context));
}

std::vector<int> RandomValue::PinVariants() const {
  std::vector<const Impl*> all;
  Distributions(*impl_, &all);
  std::vector<int> variants;
  for (const Impl* d : all) variants.push_back(VariantsOf(*d));
  return variants;
}

std::string RandomValue::PinText(const Pin& pin) const {
  const Impl& d = DistributionOf(*impl_, pin.distribution);
  const bool high = pin.variant == 1;
  const std::string end = high ? "the high end of its support (" : "the low end of its support (";
  switch (d.kind) {
    case Kind::kUniform: return end + config::FormatNumber(high ? d.high : d.low) + ")";
    case Kind::kInteger: return end + std::to_string(high ? d.last : d.first) + ")";
    case Kind::kNormal:
      return d.clip ? end + config::FormatNumber((*d.clip)[high ? 1 : 0]) + ")"
                    : "its mean (" + config::FormatNumber(d.low) + ")";
    case Kind::kChoice: {
      const auto k = static_cast<size_t>(pin.variant);
      const Impl& option = *d.children[k];
      const std::string name = !d.names[k].empty() ? d.names[k] : option.node.IsScalar() ? option.node.text : "";
      return "its option " + std::to_string(k) + (name.empty() ? "" : " (" + config::Quoted(name) + ")");
    }
    default: return "";
  }
}

std::pair<config::Source, std::string> RandomValue::PinPlace(int distribution) const {
  const Impl& d = DistributionOf(*impl_, distribution);
  return {d.node.source, d.path};
}

bool RandomValue::random() const { return IsRandom(*impl_); }

std::vector<std::string> RandomValue::Columns(const std::string& key) const { return ColumnsOf(*impl_, key); }

Node RandomValue::Draw(math::CounterRng* rng, const std::string& key, const CellSink& cells, const Pin* pin) const {
  return DrawImpl(*impl_, rng, key, cells, pin);
}

std::int64_t RandomValue::MaxCount() const {
  return impl_->kind == Kind::kRepeat ? MaxCountOf(*impl_->children[0]) : 0;
}

}  // namespace testbed::sweep
