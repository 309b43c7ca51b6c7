// Routes of the fitted model: GET /v1/model, GET /v1/model/versions, GET/POST /v1/predict,
// GET /v1/predict/rpm and POST /v1/calibrate. Each answers from the model the registry holds for
// the requested preset (default "paper"), so a refit switches them all at once.
#pragma once

#include "api/router.hpp"
#include "api/service_context.hpp"

namespace repose::api {

// Most points one batch prediction or calibration may carry.
inline constexpr std::size_t kMaxBatchPoints = 10000;

void add_model_routes(Router& router, ServiceContext& context);

}  // namespace repose::api
