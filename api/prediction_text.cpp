#include "api/prediction_text.hpp"

#include <charconv>
#include <cmath>

#include "api/json_response.hpp"

namespace repose::api {
namespace {

// Appends "key": (keys here are plain ASCII names that need no escaping).
void append_key(std::string* out, const char* key) {
  out->push_back('"');
  out->append(key);
  out->append("\":");
}

void append_pair(std::string* out, const std::array<double, 2>& v) {
  out->push_back('[');
  append_number(out, v[0]);
  out->push_back(',');
  append_number(out, v[1]);
  out->push_back(']');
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
  append_key(out, "model_drum_diameter_m");
  append_number(out, s->model_drum_diameter_m);
  out->push_back(',');
  append_key(out, "diameter_ratio");
  append_number(out, s->diameter_ratio);
  out->push_back(',');
  append_key(out, "model_drum_rpm");
  append_number(out, s->model_drum_rpm);
  out->push_back(',');
  append_key(out, "model_d_over_d50");
  append_number(out, s->model_d_over_d50);
  out->push_back(',');
  append_key(out, "d_over_d50");
  if (s->d_over_d50)
    append_number(out, *s->d_over_d50);
  else
    out->append("null");
  out->push_back(',');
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

void append_prediction_keys(std::string* out, const model::Prediction& p,
                            const model::Observation& q,
                            const std::optional<service::ScaleUp>& scale) {
  append_key(out, "aor_deg");
  append_number(out, p.aor_deg);
  out->push_back(',');
  append_key(out, "ci95_deg");
  append_pair(out, p.ci95_deg);
  out->push_back(',');
  append_key(out, "pi95_deg");
  append_pair(out, p.pi95_deg);
  out->push_back(',');
  append_key(out, "se_mean_deg");
  append_number(out, p.se_mean_deg);
  out->push_back(',');
  append_key(out, "froude");
  append_number(out, q.froude);
  out->push_back(',');
  append_key(out, "drum_diameter_m");
  append_number(out, q.drum_diameter_m);
  out->push_back(',');
  append_key(out, "extrapolation");
  out->append(p.extrapolation ? "true" : "false");
  out->push_back(',');
  append_key(out, "outside_domain");
  out->push_back('[');
  for (std::size_t i = 0; i < p.outside_domain.size(); ++i) {
    if (i) out->push_back(',');
    out->append(json_text(p.outside_domain[i]));  // a covariate's name is a dataset's column
  }
  out->push_back(']');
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
