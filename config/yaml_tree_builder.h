// Builds a config::Node tree from yaml-cpp's parser events in one pass, with no yaml-cpp
// node graph in between (its bookkeeping grows faster than the document). An alias becomes
// a copy of what its anchor names; an alias inside the value it names is an error, and so
// is a document that, aliases expanded, holds more than kMaxDocumentValues values, a tag
// other than the core schema's or on a value not of its type, and a NUL in a scalar.
// Internal to config/ (not installed): it is the one place that sees yaml-cpp's events.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "config/node.h"
#include "config/scene_error.h"

namespace testbed::config {

// Values (maps, sequences, scalars and empty values) one document may hold, each alias
// counting as a copy of what it names: a scene of 10,000 obstacles holds about 100,000.
inline constexpr std::size_t kMaxDocumentValues = 1'000'000;

class YamlTreeBuilder : public YAML::EventHandler {
 public:
  using PlaceFn = std::function<Source(const YAML::Mark&)>;

  // `place` turns a parser mark into a Source; `root_path` prefixes the keys of messages
  // ("" for a file, the option's key for a command-line value); an empty root gets
  // `empty_root_source`.
  YamlTreeBuilder(PlaceFn place, std::string root_path, Source empty_root_source);

  // After Parser::HandleNextDocument(*this): where the document started, its top value
  // (kNull when it is empty), and the first problem that yaml-cpp does not see (a key that
  // is not a scalar, a repeated key, a tag refused, a NUL), in document order. The caller throws that one after
  // any syntax error, so that the report is the one YAML::Load would have given first.
  const std::optional<YAML::Mark>& document_start() const { return start_; }
  Node& root() { return root_; }
  const std::optional<SceneError>& first_key_error() const { return key_error_; }

  void OnDocumentStart(const YAML::Mark& mark) override;
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override;
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override;
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override;
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value style) override;
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value style) override;
  void OnMapEnd() override { Close(); }
  void OnAnchor(const YAML::Mark& mark, const std::string& anchor_name) override;

 private:
  // A map or sequence whose end has not been seen yet.
  struct Frame {
    Node node;
    YAML::anchor_t anchor = 0;
    std::size_t index_in_parent = 0;  // where it goes in its parent (unless a key)
    bool in_key = false;              // it is, or lies inside, a map key
    std::optional<Node> key;          // map: the key read, waiting for its value
    std::unordered_map<std::string, std::size_t> key_index;  // map: key -> entry, once large
  };
  // Where an anchored value is: a path of child indices from the root, or (for a key,
  // which the tree does not hold as a node) a copy.
  struct Anchor {
    std::string name;
    bool complete = false;
    std::vector<std::uint32_t> path;
    std::optional<Node> key_copy;
    Source source;  // as marked, before an empty value takes its key's or sequence's place
  };

  void Open(Node node, YAML::anchor_t anchor);
  void Close();
  void Add(Node node, YAML::anchor_t anchor);
  void AddValue(Frame& parent, Node node);
  void AddKey(Frame& parent, Node key);
  void Count(std::size_t values, const YAML::Mark& mark);
  void Register(YAML::anchor_t anchor, const Node& node, bool is_key);
  const Node& Resolve(const std::vector<std::uint32_t>& path) const;
  std::string PathOf(std::size_t depth) const;  // the key path of frames_[depth] (depth < size)
  std::string CurrentPath() const;              // the key path of the container being built
  std::string NextPath() const;                 // the key path of the value to come
  void RecordKeyError(SceneError error);
  std::string ValuePath() const;  // NextPath(), or "<yaml>" at the top
  // Why a tag may not stand on this scalar or collection, or nothing: only the core
  // schema's !!str, !!int, !!float, !!bool, !!null (scalars that read as their type),
  // !!map and !!seq are accepted.
  static std::optional<std::string> TagProblem(const std::string& tag, const std::string& text);
  static std::optional<std::string> CollectionTagProblem(const std::string& tag, const std::string& kind);

  PlaceFn place_;
  std::string root_path_;
  Source empty_root_source_;
  std::optional<YAML::Mark> start_;
  Node root_;
  std::vector<Frame> frames_;
  std::vector<Anchor> anchors_;  // by yaml-cpp's anchor number (1, 2, ...)
  std::string pending_anchor_name_;
  std::size_t values_ = 0;
  std::optional<SceneError> key_error_;
};

}  // namespace testbed::config
