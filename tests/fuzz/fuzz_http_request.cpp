// libFuzzer target: raw bytes as they arrive on one connection of `repose serve`. Each request is
// parsed by a Beast request_parser with the server's limits (server/http_server.cpp do_read),
// answered as Session::on_read / handle answer it (413 for a header or body over the limit, 400
// for malformed HTTP, else api::parse_target, the header fields and Router::dispatch over the full
// route table), and checked (fuzz_service.hpp: never 500, JSON when it says JSON, serialisable).
// Up to kMaxRequests requests per input, as keep-alive pipelining sends them, so a request can
// see what an earlier one of the same input stored (the store is fresh for every input).
// No route of the table runs a simulation (jobs and sweeps are only queued; no worker runs), so
// no path is skipped.
#include <boost/asio/buffer.hpp>
#include <boost/beast/core/error.hpp>
#include <boost/beast/http.hpp>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "api/error.hpp"
#include "server/http_server.hpp"
#include "tests/fuzz/fuzz_service.hpp"

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using namespace repose;

constexpr int kMaxRequests = 8;
constexpr std::size_t kHeaderLimit = 16 * 1024;  // as Session::do_read

// Session::handle: the Beast request as the router sees it.
void handle(fuzz::Service& service, http::request<http::string_body>&& req) {
  const auto started = std::chrono::steady_clock::now();
  api::Request request;
  const std::string method(req.method_string());
  const std::string target(req.target());
  const bool head = req.method() == http::verb::head;  // answered as GET without the body
  request.method = head ? "GET" : method;
  std::string pattern = "unmatched";
  api::Response response;
  const auto hosts = req.equal_range(http::field::host);
  const auto host_lines = std::distance(hosts.first, hosts.second);
  if (!api::parse_target(target, &request)) {
    response = api::error_response(400, "bad_request", "malformed request target");
  } else if (host_lines > 1 || (host_lines == 0 && req.version() >= 11)) {
    response = api::error_response(400, "bad_request", "one Host line", "Host");
  } else {
    request.body = std::move(req.body());
    request.content_type = std::string(req[http::field::content_type]);
    request.accept = std::string(req[http::field::accept]);
    request.authorization = std::string(req[http::field::authorization]);
    request.if_none_match = std::string(req[http::field::if_none_match]);
    request.host = std::string(req[http::field::host]);
    request.origin = std::string(req[http::field::origin]);
    response = service.router.dispatch(request, &pattern);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  service.metrics.record(method, pattern, response.status, seconds);
  fuzz::check_response(service, method + " " + fuzz::excerpt(target), response);
  fuzz::check_serialises(response, req.version(), req.keep_alive());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Service& service = fuzz::fixture().next_input();
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  for (int n = 0; n < kMaxRequests; ++n) {
    http::request_parser<http::string_body> parser;
    parser.body_limit(server::kMaxBodyBytes);
    parser.header_limit(kHeaderLimit);
    beast::error_code ec;
    // The input is everything the client sends before it closes: need_more with nothing left is
    // the end of the stream, as http::async_read sees it.
    while (!parser.is_done()) {
      const std::size_t used = parser.put(net::buffer(rest.data(), rest.size()), ec);
      rest.remove_prefix(used);
      if (!ec && used == 0 && !parser.is_done()) ec = http::error::need_more;  // no progress
      if (ec == http::error::need_more) {
        ec = {};
        if (used > 0 && !rest.empty()) continue;
        if (parser.got_some())
          parser.put_eof(ec);
        else
          ec = http::error::end_of_stream;
        break;
      }
      if (ec) break;
    }
    // Session::on_read.
    if (ec == http::error::end_of_stream) return 0;
    if (ec == http::error::body_limit || ec == http::error::header_limit) {
      const bool body = ec == http::error::body_limit;
      const api::Response r = api::error_response(
          413, "too_large",
          body ? "the request body exceeds " + std::to_string(server::kMaxBodyBytes) + " bytes"
               : "the request header exceeds 16384 bytes");
      const auto& header = parser.get();
      const std::string request =
          std::string(header.method_string()) + " " + fuzz::excerpt(std::string(header.target()));
      fuzz::check_response(service, request, r);
      fuzz::check_serialises(r, 11, false);
      return 0;
    }
    if (ec.category() == beast::error_code(http::error::bad_version).category() &&
        ec != http::error::partial_message) {
      const api::Response r =
          api::error_response(400, "bad_request", "malformed HTTP request: " + ec.message());
      fuzz::check_response(service, "(malformed: " + ec.message() + ")", r);
      fuzz::check_serialises(r, 11, false);
      return 0;
    }
    if (ec || !parser.is_done()) return 0;  // cut short: the connection is dropped
    const bool keep_alive = parser.get().keep_alive();
    handle(service, parser.release());
    if (!keep_alive || rest.empty()) return 0;
  }
  return 0;
}
