#include "api/prediction_text.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

#include "api/json_response.hpp"

namespace repose::api {
namespace {

// Appends "key": (keys here are plain ASCII names that need no escaping).
void append_key(std::string* out, const char* key) {
  out->push_back('"');
  out->append(key);
  out->append("\":");
}

// Appends "key":v, with v as append_number writes it.
void append_field(std::string* out, const char* key, double v) {
  append_key(out, key);
  append_number(out, v);
  out->push_back(',');
}

// "scale_up":null, or {basis, extrapolated, model_drum_diameter_m, diameter_ratio,
// model_drum_rpm, model_d_over_d50, d_over_d50, warning}.
void append_scale_up(std::string* out, const std::optional<service::ScaleUp>& s) {
  append_key(out, "scale_up");
  if (!s) {
    out->append("null");
    return;
  }
  out->append("{\"basis\":\"froude_similarity\",\"extrapolated\":[");
  if (s->drum_outside) out->append("\"drum_diameter_m\"");
  if (s->d_over_d50_outside) out->append(s->drum_outside ? ",\"d_over_d50\"" : "\"d_over_d50\"");
  out->append("],");
  append_field(out, "model_drum_diameter_m", s->model_drum_diameter_m);
  append_field(out, "diameter_ratio", s->diameter_ratio);
  append_field(out, "model_drum_rpm", s->model_drum_rpm);
  append_field(out, "model_d_over_d50", s->model_d_over_d50);
  // Unknown without a particle size: NaN, which append_number writes as null.
  append_field(out, "d_over_d50", s->d_over_d50.value_or(std::nan("")));
  append_key(out, "warning");
  const char* warning = service::scale_up_warning(*s);
  if (*warning) {
    out->push_back('"');
    out->append(warning);  // plain ASCII without quotes or backslashes
    out->push_back('"');
  } else {
    out->append("null");
  }
  out->push_back('}');
}

}  // namespace

void append_number(std::string* out, double v) {
  if (!std::isfinite(v)) {
    out->append("null");
    return;
  }
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out->append(buffer, ec == std::errc() ? end : buffer);
}

namespace {

// The writer behind append_prediction_keys: straight into a buffer the caller made large enough
// (kKeysBound plus the outside_domain names), literals as fixed-size copies. A batch writes
// 10 000 of these: no per-key capacity check or strlen.
constexpr std::size_t kNumberBound = 32;  // to_chars of a double needs at most 24
constexpr std::size_t kKeysBound = 160 + 9 * kNumberBound;

template <std::size_t N>
char* put(char* p, const char (&literal)[N]) {
  std::memcpy(p, literal, N - 1);
  return p + N - 1;
}

char* put_number(char* p, double v) {
  if (!std::isfinite(v)) return put(p, "null");
  const auto [end, ec] = std::to_chars(p, p + kNumberBound, v);
  return ec == std::errc() ? end : p;
}

char* put_pair(char* p, const std::array<double, 2>& v) {
  *p++ = '[';
  p = put_number(p, v[0]);
  *p++ = ',';
  p = put_number(p, v[1]);
  *p++ = ']';
  return p;
}

}  // namespace

void append_prediction_keys(std::string* out, const model::Prediction& p,
                            const model::Observation& q,
                            const std::optional<service::ScaleUp>& scale) {
  std::vector<std::string> names;  // a covariate's name is a dataset's column: escaped
  std::size_t names_bytes = 0;
  for (const std::string& name : p.outside_domain) {
    names.push_back(json_text(name));
    names_bytes += names.back().size() + 1;
  }
  // Written on the stack, then appended in one copy (resizing the string first would clear it).
  char stack[kKeysBound + 512];
  std::vector<char> heap;
  char* start = stack;
  if (names_bytes > 512) {
    heap.resize(kKeysBound + names_bytes);
    start = heap.data();
  }
  char* w = start;
  w = put(w, "\"aor_deg\":");
  w = put_number(w, p.aor_deg);
  w = put(w, ",\"ci95_deg\":");
  w = put_pair(w, p.ci95_deg);
  w = put(w, ",\"pi95_deg\":");
  w = put_pair(w, p.pi95_deg);
  w = put(w, ",\"se_mean_deg\":");
  w = put_number(w, p.se_mean_deg);
  w = put(w, ",\"froude\":");
  w = put_number(w, q.froude);
  w = put(w, ",\"drum_diameter_m\":");
  w = put_number(w, q.drum_diameter_m);
  w = p.extrapolation ? put(w, ",\"extrapolation\":true") : put(w, ",\"extrapolation\":false");
  w = put(w, ",\"outside_domain\":[");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) *w++ = ',';
    std::memcpy(w, names[i].data(), names[i].size());
    w += names[i].size();
  }
  *w++ = ']';
  out->append(start, static_cast<std::size_t>(w - start));
  out->push_back(',');
  append_scale_up(out, scale);
}

std::string prediction_body(const model::Prediction& p, const model::Observation& q,
                            std::int64_t version, const std::string& preset,
                            const std::optional<service::ScaleUp>& scale) {
  std::string out;
  out.reserve(scale ? 800 : 340);
  out.push_back('{');
  append_prediction_keys(&out, p, q, scale);
  out.append(",\"model_version\":");
  out.append(std::to_string(version));
  out.append(",\"preset\":\"");
  out.append(preset);  // one of engine::preset_names(): checked before
  out.append("\"}");
  return out;
}

}  // namespace repose::api
