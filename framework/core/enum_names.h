#pragma once
// An enum's names as one table of {value, "name"} rows: a module writes each name once, in its
// table, and both directions read it (name_of, parse_name), as do its parameter's choices
// (names_of) and its messages that list the names (name_list). E.g.
//
//   inline constexpr EnumName<ShadingMode> kShadingModeNames[] = {
//       {ShadingMode::Flat, "flat"}, {ShadingMode::Gouraud, "gouraud"}, {ShadingMode::Phong, "phong"}};
//   static_assert(one_to_one(kShadingModeNames));

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gfxlab {

/// One row of an enum's name table: a value and the text that names it.
template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

/// The name `table` gives `value`; "unknown" when no row has it (a table names every value of its
/// enum, so this is a missing row, never an input).
template <typename Enum, std::size_t N>
constexpr const char* name_of(const EnumName<Enum> (&table)[N], Enum value) {
  for (const EnumName<Enum>& row : table)
    if (row.value == value) return row.name;
  return "unknown";
}

/// The value `table` names `text` (exactly, case and all), or nothing when no row is named so.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> parse_name(const EnumName<Enum> (&table)[N], std::string_view text) {
  for (const EnumName<Enum>& row : table)
    if (text == row.name) return row.value;
  return std::nullopt;
}

/// The names of `table` in row order (e.g. a choice parameter's choices).
template <typename Enum, std::size_t N>
std::vector<std::string> names_of(const EnumName<Enum> (&table)[N]) {
  std::vector<std::string> names;
  for (const EnumName<Enum>& row : table) names.emplace_back(row.name);
  return names;
}

/// The names of `table` in row order as a message lists them: ", " between them and `last` before
/// the last one ("a, b or c" by default; "a, b, c" with last ", ").
template <typename Enum, std::size_t N>
std::string name_list(const EnumName<Enum> (&table)[N], std::string_view last = " or ") {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) list += i + 1 == N ? last : std::string_view(", ");
    list += table[i].name;
  }
  return list;
}

/// True when no two rows of `table` share a value or a name, so that parse_name inverts name_of
/// (static_assert it beside each table).
template <typename Enum, std::size_t N>
constexpr bool one_to_one(const EnumName<Enum> (&table)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j)
      if (table[i].value == table[j].value || std::string_view(table[i].name) == table[j].name) return false;
  return true;
}

}  // namespace gfxlab
