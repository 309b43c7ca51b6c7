// Routes of the fitted model, all registered by add_model_routes: GET /v1/model and
// GET /v1/model/versions (model_routes.cpp), GET/POST /v1/predict and GET /v1/predict/rpm
// (predict_routes.cpp), POST /v1/calibrate (calibrate_route.cpp). Each answers from the model the
// registry holds for the requested preset (default "paper"), so a refit switches them all at
// once. Handlers are plain functions of the request; safe from many threads.
#pragma once

#include <cstddef>

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

// Most points one batch prediction or calibration may carry.
inline constexpr std::size_t kMaxBatchPoints = 10000;

void add_model_routes(Router& router, service::App& context);  // every route above
void add_predict_routes(Router& router, service::App& context);
void add_calibrate_route(Router& router, service::App& context);

}  // namespace repose::api
