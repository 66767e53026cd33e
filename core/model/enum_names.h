#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

// The one way an enum gets its names at the edges (SQL, JSON, CSV, flags, URLs): a table of
// (value, name) pairs beside the enum's Name(E) and ParseE(name) -> optional, which only look it
// up here. A value missing from its table (never, for a complete table) is named "unknown".
// Header-only and standard-library-only, so it sits in the lowest layer (core/model, whose own
// enums use it) and every layer above uses the same one: core/protocol's states, the client's
// fit models, plot kinds and row formats.

namespace hopsweep::model {

template <class Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, std::string_view>, N>;

template <class Enum, std::size_t N>
constexpr std::string_view NameIn(const EnumNames<Enum, N>& table, Enum value) {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "unknown";
}

template <class Enum, std::size_t N>
constexpr std::optional<Enum> ParseIn(const EnumNames<Enum, N>& table, std::string_view name) {
  for (const auto& [e, n] : table) {
    if (n == name) return e;
  }
  return std::nullopt;
}

// Every name in table order, "a|b|c": what an error message offers.
template <class Enum, std::size_t N>
std::string NamesIn(const EnumNames<Enum, N>& table) {
  std::string names;
  for (const auto& [e, name] : table) names += (names.empty() ? "" : "|") + std::string(name);
  return names;
}

}  // namespace hopsweep::model
