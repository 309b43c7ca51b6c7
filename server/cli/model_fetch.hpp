// Fetching a model the service fitted, for `--model http://HOST:PORT/v1/model?preset=P`: one
// HTTP/1.1 GET over plain TCP, bounded by a timeout, answering the body of a 200. Throws
// std::runtime_error naming the URL and why (unreachable, timed out, the status and body of a
// refusal). Not thread-safe to share; each call uses its own connection.
#pragma once

#include <chrono>
#include <string>

namespace repose::cli {

// True for "http://..." (the only scheme fetched; https is not supported).
bool is_http_url(const std::string& s);

// The body of GET url's 200 answer.
std::string http_get(const std::string& url,
                     std::chrono::milliseconds timeout = std::chrono::seconds(10));

}  // namespace repose::cli
