// GET /v1/presets: every preset the engine knows (engine::preset_names()), what it is for, the
// drum, particles and run length its spec sets, how many results of it are stored, and which
// preset each route takes when a request names none. The route defaults are read from the
// router's own table (the `preset` query parameters and body fields it documents, whose
// defaults come from api/presets.hpp), so they cannot drift from what the handlers do. Add it
// before serving; the answer is built per request and is safe from many threads.
#pragma once

#include <nlohmann/json.hpp>

#include "api/router.hpp"
#include "service/app.hpp"

namespace repose::api {

void add_preset_routes(Router& router, service::App& context);

// The route defaults of `router`: [{"method", "path", "in": "query"|"body", "preset"}], in the
// router's order (what GET /v1/presets lists as route_defaults).
nlohmann::json preset_route_defaults(const Router& router);

}  // namespace repose::api
