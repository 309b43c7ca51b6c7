// server/http_wire.hpp writes an answer byte for byte as Beast's serializer writes the same
// message (the way the server built answers before: set the fields, keep_alive, prepare_payload,
// a HEAD's body cleared after), over statuses, versions, keep-alive, HEAD and optional headers.
#include "server/http_wire.hpp"

#include <gtest/gtest.h>

#include <boost/beast/http.hpp>

#include <sstream>

namespace repose::server {
namespace {

namespace http = boost::beast::http;

std::string beast_wire(const api::Response& r, unsigned version, bool keep_alive, bool head) {
  http::response<http::string_body> res;
  res.version(version);
  res.result(static_cast<unsigned>(r.status));
  res.set(http::field::server, "repose");
  res.set(http::field::content_type, r.content_type);
  res.set("X-Content-Type-Options", "nosniff");
  if (!r.etag.empty()) res.set(http::field::etag, r.etag);
  if (!r.cache_control.empty()) res.set(http::field::cache_control, r.cache_control);
  if (!r.location.empty()) res.set(http::field::location, r.location);
  if (!r.allow.empty()) res.set(http::field::allow, r.allow);
  res.keep_alive(keep_alive);
  res.body() = r.body;
  res.prepare_payload();
  if (head) res.body().clear();
  std::ostringstream out;
  out << res;
  return out.str();
}

TEST(HttpWire, WritesWhatBeastWrites) {
  std::vector<api::Response> answers;
  api::Response ok;
  ok.body = R"({"aor_deg":42.3})";
  ok.etag = "\"abc\"";
  ok.cache_control = "no-cache";
  answers.push_back(ok);
  api::Response queued;
  queued.status = 202;
  queued.body = R"({"id":7})";
  queued.location = "/v1/jobs/7";
  answers.push_back(queued);
  api::Response refused;
  refused.status = 405;
  refused.body = R"({"error":{}})";
  refused.allow = "GET, DELETE";
  answers.push_back(refused);
  api::Response not_modified;
  not_modified.status = 304;
  not_modified.etag = "\"abc\"";
  answers.push_back(not_modified);
  api::Response empty;
  empty.status = 200;
  empty.content_type = "text/csv";
  answers.push_back(empty);
  for (int status : {201, 400, 404, 413, 415, 422, 429, 500, 503, 507}) {
    api::Response e;
    e.status = status;
    e.body = "{}";
    answers.push_back(e);
  }
  for (const api::Response& r : answers)
    for (unsigned version : {10u, 11u})
      for (bool keep_alive : {false, true})
        for (bool head : {false, true})
          EXPECT_EQ(wire_response(r, version, keep_alive, head),
                    beast_wire(r, version, keep_alive, head))
              << r.status << " HTTP/" << version << " keep-alive " << keep_alive << " head "
              << head;
}

}  // namespace
}  // namespace repose::server
