// Cursor paging of the listings (GET /v1/jobs newest first, GET /v1/results oldest first): the
// `cursor` query parameter, which continues after the last item of the page that answered it as
// `next_cursor`, so pages do not shift as items arrive; `offset` still works but not with it. A
// cursor is opaque to clients (today an item's id as decimal text). Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "api/http_types.hpp"
#include "api/param_doc.hpp"

namespace repose::api {

// The `cursor` parameter; `order` says what it continues ("older jobs", "newer results").
ParamDoc page_cursor_param(const std::string& order);

// The cursor's position, none when absent; 400 bad_request (field cursor) when it is not one
// this server answered, or when `offset` (offset_name) is sent with it.
std::optional<std::int64_t> param_cursor(const Request& request, const ParamDoc& cursor,
                                         const std::string& offset_name = "offset");

// A page's `next_cursor`: the cursor text, or null when the page is the last.
nlohmann::json next_cursor_json(const std::optional<std::int64_t>& position);

}  // namespace repose::api
