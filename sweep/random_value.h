// A value of a sweep file that may be drawn at random: a plain YAML value, a distribution
// (uniform, normal with clipping, integer, choice), a repeated tree (a random number of
// obstacles; repeats inside repeats make at most kMaxRepeat items in all), or a map or
// sequence holding such values. Parsed once from the sweep file; each run draws a YAML
// tree from it and the cells of its results columns.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "config/node.h"
#include "math/counter_rng.h"

namespace testbed::sweep {

// Receives the text of one results column (its name relative to the value's key).
using CellSink = std::function<void(const std::string& column, std::string text)>;

class RandomValue {
 public:
  // Parses `node` (the value of key `path` in the sweep file). A map with the one key
  // uniform, normal, integer, choice or repeat is a distribution; anything else is
  // copied, its maps and sequences searched for distributions. Bad parameters (low >
  // high, a negative standard deviation, an empty choice) are SceneErrors at the node.
  static RandomValue Parse(const config::Node& node, const std::string& path);

  // Whether anything in the value is drawn.
  bool random() const;

  // The columns it fills, in order: `key` for a drawn scalar or a choice, `key.count` for
  // a repeat, then the repeated item's columns for each index up to the largest count.
  std::vector<std::string> Columns(const std::string& key) const;

  // One distribution of the value held at one point of its support, for the loader's
  // checks of a sweep against its base scene: variant 0 and 1 are the low and high end
  // of a uniform, an integer or a clipped normal (an unclipped normal has one, its mean),
  // variant k of a choice is its option k.
  struct Pin {
    int distribution = 0;  // in the order Parse met them, 0 ... Distributions() - 1
    int variant = 0;
  };
  // Each distribution's number of variants, in order.
  std::vector<int> PinVariants() const;
  // Where the distribution was written, and its key path ("random.goal.x.uniform").
  std::pair<config::Source, std::string> PinPlace(int distribution) const;
  // What the pinned value is, for messages: "the high end of its support (1.5)",
  // "its option 3 ('nonsense')".
  std::string PinText(const Pin& pin) const;

  // Draws the value (its nodes keep the sweep file's places) and reports each drawn
  // cell (numbers in their shortest exact text; a choice's option or its name); with
  // `pin`, that distribution takes its variant instead of a draw.
  config::Node Draw(math::CounterRng* rng, const std::string& key, const CellSink& cells,
                    const Pin* pin = nullptr) const;

  // The largest count a repeat can draw (for its columns); 0 when not a repeat.
  std::int64_t MaxCount() const;

  struct Impl;

 private:
  explicit RandomValue(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;  // immutable: copies share it, runs read it concurrently
};

}  // namespace testbed::sweep
