#include "api/batch_points.hpp"

#include <charconv>

namespace repose::api {
namespace {

// A cursor over the body; every reader returns false on anything it does not read exactly.
struct Scanner {
  const char* p;
  const char* end;

  void blanks() {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
  }
  bool take(char c) {
    blanks();
    if (p == end || *p != c) return false;
    ++p;
    return true;
  }
  bool peek(char c) {
    blanks();
    return p < end && *p == c;
  }
  // A string without escapes or control characters (anything else: not ours to read).
  bool string(std::string_view* out) {
    if (!take('"')) return false;
    const char* start = p;
    while (p < end && *p != '"') {
      const auto c = static_cast<unsigned char>(*p);
      if (c == '\\' || c < 0x20 || c >= 0x80) return false;  // escapes, controls, non-ASCII
      ++p;
    }
    if (p == end) return false;
    *out = std::string_view(start, static_cast<std::size_t>(p - start));
    ++p;
    return true;
  }
  // A JSON number token (RFC 8259 grammar); *integer when it has no fraction and no exponent.
  bool number_token(std::string_view* out, bool* integer) {
    blanks();
    const char* start = p;
    if (p < end && *p == '-') ++p;
    if (p == end) return false;
    if (*p == '0') {
      ++p;
    } else if (*p >= '1' && *p <= '9') {
      while (p < end && *p >= '0' && *p <= '9') ++p;
    } else {
      return false;
    }
    *integer = true;
    if (p < end && *p == '.') {
      *integer = false;
      ++p;
      if (p == end || *p < '0' || *p > '9') return false;
      while (p < end && *p >= '0' && *p <= '9') ++p;
    }
    if (p < end && (*p == 'e' || *p == 'E')) {
      *integer = false;
      ++p;
      if (p < end && (*p == '+' || *p == '-')) ++p;
      if (p == end || *p < '0' || *p > '9') return false;
      while (p < end && *p >= '0' && *p <= '9') ++p;
    }
    *out = std::string_view(start, static_cast<std::size_t>(p - start));
    return true;
  }
  // A number as nlohmann::json's get<double>() gives it: a float token correctly rounded (as
  // strtod), an integer token as its integer (so -0 is +0). Finite only.
  bool number(double* out) {
    std::string_view token;
    bool integer = false;
    if (!number_token(&token, &integer)) return false;
    const auto [last, ec] = std::from_chars(token.data(), token.data() + token.size(), *out);
    if (ec != std::errc() || last != token.data() + token.size()) return false;
    if (integer) *out += 0.0;  // -0 -> 0, as the integer nlohmann::json reads
    return true;
  }
  bool integer(std::int64_t* out) {
    std::string_view token;
    bool is_integer = false;
    if (!number_token(&token, &is_integer) || !is_integer) return false;
    const auto [last, ec] = std::from_chars(token.data(), token.data() + token.size(), *out);
    return ec == std::errc() && last == token.data() + token.size();
  }
  bool null() {
    blanks();
    if (end - p < 4 || std::string_view(p, 4) != "null") return false;
    p += 4;
    return true;
  }
};

// One point object; each known key at most once, a value a number or null.
bool point(Scanner& s, RawPoint* out) {
  if (!s.take('{')) return false;
  if (s.take('}')) return true;
  unsigned seen = 0;
  do {
    std::string_view key;
    if (!s.string(&key) || !s.take(':')) return false;
    std::optional<double>* slot = nullptr;
    unsigned bit = 0;
    if (key == "mu_s") {
      slot = &out->mu_s, bit = 1;
    } else if (key == "mu_r") {
      slot = &out->mu_r, bit = 2;
    } else if (key == "rpm") {
      slot = &out->rpm, bit = 4;
    } else if (key == "drum_diameter_m") {
      slot = &out->drum_diameter_m, bit = 8;
    } else {
      return false;  // unknown here: a covariate, or an unknown key (the general path's 400)
    }
    if (seen & bit) return false;
    seen |= bit;
    if (!s.null()) {
      double v = 0;
      if (!s.number(&v)) return false;
      *slot = v;
    }
  } while (s.take(','));
  return s.take('}');
}

}  // namespace

std::optional<RawBatch> scan_json_batch(std::string_view body, std::size_t max_points) {
  Scanner s{body.data(), body.data() + body.size()};
  RawBatch out;
  if (!s.take('{')) return std::nullopt;
  bool points = false, preset = false, version = false;
  if (!s.peek('}')) {
    do {
      std::string_view key;
      if (!s.string(&key) || !s.take(':')) return std::nullopt;
      if (key == "points" && !points) {
        points = true;
        if (!s.take('[')) return std::nullopt;
        if (!s.take(']')) {
          do {
            if (out.points.size() == max_points) return std::nullopt;
            if (!point(s, &out.points.emplace_back())) return std::nullopt;
          } while (s.take(','));
          if (!s.take(']')) return std::nullopt;
        }
      } else if (key == "preset" && !preset) {
        preset = true;
        std::string_view v;
        if (!s.string(&v)) return std::nullopt;
        out.preset = std::string(v);
      } else if (key == "model_version" && !version) {
        version = true;
        std::int64_t v = 0;
        if (!s.integer(&v)) return std::nullopt;
        out.model_version = v;
      } else {
        return std::nullopt;
      }
    } while (s.take(','));
  }
  if (!s.take('}') || !points) return std::nullopt;
  s.blanks();
  if (s.p != s.end) return std::nullopt;
  return out;
}

std::optional<RawPoint> scan_point(std::string_view text) {
  Scanner s{text.data(), text.data() + text.size()};
  RawPoint out;
  if (!point(s, &out)) return std::nullopt;
  s.blanks();
  if (s.p != s.end) return std::nullopt;
  return out;
}

}  // namespace repose::api
