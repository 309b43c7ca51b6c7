// Entity tags for conditional GETs: the router tags every 200 answer to a GET with an ETag of its
// body (unless the handler set one) and answers 304 with no body when the request's
// If-None-Match names it, so a poller that sends back the tag it holds gets a few header bytes
// when nothing changed. Stateless functions; thread-safe.
#pragma once

#include <string>
#include <string_view>

namespace repose::api {

// A strong tag ("16 hex digits", quotes included) of the media type and body: equal answers get
// equal tags within one build of the server.
std::string body_etag(std::string_view content_type, std::string_view body);

// True when the If-None-Match header value (a comma-separated list of tags, weak W/ tags
// compared by their opaque part, or "*") names `etag`.
bool etag_matches(std::string_view if_none_match, std::string_view etag);

}  // namespace repose::api
