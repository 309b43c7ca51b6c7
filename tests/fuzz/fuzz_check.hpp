// The failure report every fuzz target uses: a printable excerpt of the offending bytes, then
// abort(), which libFuzzer reports as a crash and saves the input of.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace repose::fuzz {

// A printable excerpt of bytes (C escapes, at most `limit` bytes) for failure reports.
inline std::string excerpt(std::string_view bytes, std::size_t limit = 600) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size() && i < limit; ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c >= 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (bytes.size() > limit) out += "... (" + std::to_string(bytes.size()) + " bytes)";
  return out;
}

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "\n==fuzz check failed== %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace repose::fuzz
