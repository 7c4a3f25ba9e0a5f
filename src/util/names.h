#pragma once
// The names of an enumeration's values in one table, which both parses a
// name and names a value: the quality presets, the object's modes.
#include "util/error.h"

#include <cstddef>
#include <string>
#include <utility>

namespace vlf {

template <typename Enum> using Named = std::pair<Enum, const char*>;

// The name of `value` in `names` ("unknown" for a value it lacks).
template <typename Enum, std::size_t N> const char* nameIn(const Named<Enum> (&names)[N], Enum value) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  return "unknown";
}

// The value `name` names in `names`; otherwise ParameterError on `parameter`:
// "NAME: unknown KIND (expected a, b or c)".
template <typename Enum, std::size_t N>
Enum valueNamed(const Named<Enum> (&names)[N], const std::string& name, const char* parameter, const char* kind) {
  std::string expected;
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i].second == name) return names[i].first;
    expected += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i].second);
  }
  throw ParameterError(parameter, name + ": unknown " + kind + " (expected " + expected + ")");
}

} // namespace vlf
