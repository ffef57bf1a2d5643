// One name table per enumeration: how its values are spelled in scene files, outputs and
// on the command line, and the noun that messages use for it ("camera", "plant").
// ToString, the schema reader, the CLI and the tests all read the same table.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace testbed::config {

// Tag<T>{} selects the schema or name table of T by argument-dependent lookup.
template <class T>
struct Tag {};

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
struct EnumNames {
  std::string_view what;  // the noun of messages: "unknown camera 'x'"
  std::array<EnumName<E>, N> entries;

  constexpr std::string_view Name(E value) const {
    for (const EnumName<E>& e : entries) {
      if (e.value == value) return e.name;
    }
    return "?";
  }
  constexpr std::optional<E> Find(std::string_view name) const {
    for (const EnumName<E>& e : entries) {
      if (e.name == name) return e.value;
    }
    return std::nullopt;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> out;
    for (const EnumName<E>& e : entries) out.emplace_back(e.name);
    return out;
  }
};

// An enumeration E has a table when `NamesOf(Tag<E>{})` finds one.
template <class E>
concept NamedEnum = requires { NamesOf(Tag<E>{}).Name(E{}); };

}  // namespace testbed::config
