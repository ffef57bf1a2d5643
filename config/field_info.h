// What a schema declaration says about one field besides its key and member (unit, bound,
// documentation, which enumeration value uses it) and about one variant member.
#pragma once

#include <string_view>
#include <vector>

#include "config/range.h"

namespace testbed::config {

// What a field declaration says besides its key and member.
struct FieldInfo {
  std::string_view unit;   // "m", "rad/s", ...; "" dimensionless
  Range range;             // for numbers, each element of a vector
  std::string_view doc;    // one line for the docs and the missing-key hint
  bool required = false;   // no default: the scene must give it
  std::string_view shape;  // vectors: "[x, y]"; sequences: what an element is
  std::string_view items;  // sequences: the plural noun of messages ("obstacles")
  bool path = false;       // strings: a file, relative to the scene file's folder; must exist
  // Used only when the enumeration field `when_key` of the same map holds one of `when`;
  // the key is an error otherwise.
  std::string_view when_key;
  std::vector<std::string_view> when;
  std::string_view default_doc;  // the docs' default column, when the initialiser is not it
  // Maps: a scalar given instead of the map stands for `{scalar_key: scalar}` (so that
  // `plots: false` means `plots: {enabled: false}`).
  std::string_view scalar_key;
  // The canonical writer leaves the key out while its value writes as the default's does:
  // a key added later then leaves older scenes' canonical form (and scene_hash) as it was.
  bool omit_default = false;
};

struct VariantInfo {
  std::string_view what;  // the noun of messages: "motion type", "cost"
  std::string_view doc;
  bool required = false;       // false: the member's default alternative when absent
  std::string_view fields_in;  // "" the alternative's keys sit in this map; else in this child map
};

}  // namespace testbed::config
