// The JSON text of predictions, written without a JSON tree (GET /v1/predict is the service's
// hot path): the one writer GET /v1/predict and POST /v1/predict share, so both answer the same
// keys with numbers in the same form, the shortest decimal that reads back as the same double
// (std::to_chars; the digits nlohmann::json writes elsewhere, without its ".0" on whole
// numbers). Angles in deg, diameters in m. Stateless; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "model/observation.hpp"
#include "model/predict.hpp"
#include "service/scale_up.hpp"

namespace repose::api {

// Appends v as the shortest decimal that reads back exactly (null when not finite).
void append_number(std::string* out, double v);

// Appends the keys of one prediction at query q, without braces: aor_deg, ci95_deg, pi95_deg,
// se_mean_deg, froude, drum_diameter_m, extrapolation, outside_domain, scale_up (null, or what
// a prediction at another drum or particle size rests on: service/scale_up.hpp).
void append_prediction_keys(std::string* out, const model::Prediction& p,
                            const model::Observation& q,
                            const std::optional<service::ScaleUp>& scale = std::nullopt);

// The body of GET /v1/predict: the keys above plus model_version and preset.
std::string prediction_body(const model::Prediction& p, const model::Observation& q,
                            std::int64_t version, const std::string& preset,
                            const std::optional<service::ScaleUp>& scale = std::nullopt);

}  // namespace repose::api
