// The one mechanism from an enum's values to the names the database, the API, the CLI and the
// documents write them as, and back. An enum with names declares beside itself one constexpr
// table of {value, name} pairs, listing its values in order (checked by a static_assert of
// is_dense), and a constexpr function enum_names(E) in its namespace returning that table as a
// span (found by argument-dependent lookup); storage/records.hpp's JobStatus is an example.
// names::name_of, parse, all_values, all_names and joined_names then work for it. Tables are
// constexpr data; everything here is pure and thread-safe. Standard library only, so that every
// module may include it.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace repose::names {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

// True when the table lists each value 0, 1, 2, ... in order, with distinct non-empty names: then
// name_of() indexes it, and a value listed twice or left out before the last fails the
// static_assert beside the table (a last value left out is caught by the table's test, which
// spells out every name: tests/storage/enum_names_test.cpp).
template <class E, std::size_t N>
constexpr bool is_dense(const EnumName<E> (&table)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(table[i].value) != i || table[i].name.empty()) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (table[j].name == table[i].name) return false;
  }
  return true;
}

// The name of a value (a value outside the table, which a dense table's enum cannot hold
// without a cast, gets its first name).
template <class E>
constexpr std::string_view name_of(E value) {
  const auto table = enum_names(E{});
  const auto i = static_cast<std::size_t>(value);
  return i < table.size() ? table[i].name : table.front().name;
}

// The value a name stands for (exact, case-sensitive), or nullopt.
template <class E>
constexpr std::optional<E> parse(std::string_view text) {
  for (const EnumName<E>& entry : enum_names(E{}))
    if (entry.name == text) return entry.value;
  return std::nullopt;
}

// Every value, in the table's order.
template <class E>
std::vector<E> all_values() {
  std::vector<E> out;
  for (const EnumName<E>& entry : enum_names(E{})) out.push_back(entry.value);
  return out;
}

// Every name, in the table's order (for a JSON Schema enum, a CLI choice).
template <class E>
std::vector<std::string> all_names() {
  std::vector<std::string> out;
  for (const EnumName<E>& entry : enum_names(E{})) out.emplace_back(entry.name);
  return out;
}

// "a, b, c": the names for a message.
template <class E>
std::string joined_names(std::string_view separator = ", ") {
  std::string out;
  for (const EnumName<E>& entry : enum_names(E{})) {
    if (!out.empty()) out += separator;
    out += entry.name;
  }
  return out;
}

}  // namespace repose::names
