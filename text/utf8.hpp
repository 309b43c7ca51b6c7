// UTF-8 well-formedness, checked where bytes from a request become text the service keeps or
// echoes (paths, query parameters, CSV bodies): such text must serialise as JSON without error.
// Pure function; thread-safe.
#pragma once

#include <cstddef>
#include <string_view>

namespace repose::text {

// Byte offset of the first byte that does not start or continue a well-formed UTF-8 sequence
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or npos when all are.
std::size_t invalid_utf8_offset(std::string_view text);
inline bool is_valid_utf8(std::string_view text) {
  return invalid_utf8_offset(text) == std::string_view::npos;
}

}  // namespace repose::text
