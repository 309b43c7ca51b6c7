// trim_blanks: s without its leading and trailing spaces and tabs (HTTP's optional whitespace
// around header list items, padding around CSV cells). Pure; thread-safe.
#pragma once

#include <string_view>

namespace repose::text {

inline std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace repose::text
