// POST /v1/predict: a batch of points answered point by point, in order, by one model version.
// JSON ({"preset","model_version","points":[..]}, at most kMaxBatchPoints points, answered as one
// JSON object) or NDJSON (one point object per line, preset and model_version in the query, at
// most kMaxNdjsonPoints points and kMaxNdjsonBodyBytes, answered one line per point and a
// summary line). Both read the common body shape with api/batch_points.hpp's scanner (no JSON
// tree) and anything else with nlohmann::json, with the same answer either way; the answer is
// built once, in the string the server writes from. Thread-safe as the App is.
#pragma once

#include <cstddef>

#include "api/http_types.hpp"
#include "service/app.hpp"

namespace repose::api {

inline constexpr std::size_t kMaxNdjsonPoints = 100000;
inline constexpr std::size_t kMaxNdjsonBodyBytes = 8 << 20;  // 8 MiB: 100 000 points with room
inline constexpr const char* kNdjsonMediaType = "application/x-ndjson";

Response post_predict(service::App& app, const Request& request);

}  // namespace repose::api
