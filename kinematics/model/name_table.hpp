// One table per enum of its values and their names: the name of a value, the value of a name, and
// the list of names for messages and menus, all from the same entries.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace kinelab {

template <class Enum, std::size_t N>
struct NameTable {
  std::array<std::pair<Enum, const char*>, N> entries;

  /// The value's name ("?" for a value not in the table, which the tables' tests rule out).
  constexpr const char* name(Enum value) const {
    for (const auto& [v, n] : entries)
      if (v == value) return n;
    return "?";
  }
  /// The value named `text`, or none.
  constexpr std::optional<Enum> parse(std::string_view text) const {
    for (const auto& [v, n] : entries)
      if (text == n) return v;
    return std::nullopt;
  }
  /// "a, b, c": the names in table order.
  std::string list() const {
    std::string text;
    for (const auto& entry : entries) text += (text.empty() ? "" : ", ") + std::string(entry.second);
    return text;
  }
  /// Position of `value` in the table (for menus), or N.
  constexpr std::size_t index(Enum value) const {
    for (std::size_t i = 0; i < N; ++i)
      if (entries[i].first == value) return i;
    return N;
  }
  static constexpr std::size_t size() { return N; }
};

}  // namespace kinelab
