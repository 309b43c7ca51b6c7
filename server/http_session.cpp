#include "server/http_session.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/write.hpp>

#include <array>
#include <charconv>
#include <cstring>

#include "api/error.hpp"
#include "server/http_server.hpp"
#include "server/http_wire.hpp"
#include "service/log.hpp"

namespace repose::server::http_detail {
namespace {

constexpr auto kDrainTimeout = std::chrono::seconds(5);
constexpr auto kStopDrainTimeout = std::chrono::seconds(1);  // a client's close, when stopping
constexpr auto kStopGrace = std::chrono::milliseconds(200);  // for a request on its way at stop()

// Every line of a header a client may repeat, joined as one comma-separated list (RFC 9110 5.3).
std::string joined_lines(const http::request<http::string_body>& req, http::field field) {
  std::string out;
  for (auto [it, end] = req.equal_range(field); it != end; ++it) {
    if (!out.empty()) out += ", ";
    out += std::string(it->value());
  }
  return out;
}

}  // namespace

Session::~Session() {
  std::lock_guard lock(shared_.mutex);
  shared_.sessions.erase(this);
}

void Session::run() {
  {
    std::lock_guard lock(shared_.mutex);
    shared_.sessions.emplace(this, weak_from_this());
  }
  net::dispatch(stream_.get_executor(),
                beast::bind_front_handler(&Session::do_read, shared_from_this()));
}

void Session::stop() {
  net::dispatch(stream_.get_executor(), [self = shared_from_this()] {
    if (self->waiting_) {  // a long-poll answers now, with what stands
      self->waiting_->request.wait_deadline = std::chrono::steady_clock::now();
      return self->wake();
    }
    if (self->busy_) return;
    beast::error_code ec;
    const bool arriving = self->buffer_.size() > 0 ||
                          (self->parser_ && self->parser_->got_some()) ||
                          self->stream_.socket().available(ec) > 0;
    if (!arriving) self->close_unless_busy_after(kStopGrace);
  });
}

void Session::do_read() {
  busy_ = false;
  if (shared_.stopping) close_unless_busy_after(kStopGrace);
  parser_.emplace();
  parser_->body_limit(shared_.largest_body);  // the route's own limit once the header is read
  parser_->header_limit(16 * 1024);
  stream_.expires_after(kIdleTimeout);
  http::async_read_header(stream_, buffer_, *parser_,
                          beast::bind_front_handler(&Session::on_header, shared_from_this()));
}

std::size_t Session::route_body_limit() const {
  const auto& h = parser_->get();
  const auto view = [](beast::string_view v) { return std::string_view(v.data(), v.size()); };
  return shared_.router.body_limit(view(h.method_string()), view(h.target()),
                                   view(h[http::field::content_type]), kMaxBodyBytes);
}

void Session::on_header(beast::error_code ec, std::size_t n) {
  if (ec || parser_->is_done()) return on_read(ec, n);  // a request without a body: read whole
  const std::size_t limit = route_body_limit();
  if (parser_->content_length().value_or(0) > limit) return on_read(http::error::body_limit, n);
  parser_->body_limit(limit);  // a chunked body counts against it as it comes
  http::async_read(stream_, buffer_, *parser_,
                   beast::bind_front_handler(&Session::on_read, shared_from_this()));
}

void Session::on_read(beast::error_code ec, std::size_t) {
  busy_ = true;
  if (ec == http::error::end_of_stream) return do_close();
  if (ec == http::error::body_limit || ec == http::error::header_limit) {
    const bool body = ec == http::error::body_limit;
    api::Response r = api::error_response(
        413, "too_large",
        body ? "the request body exceeds " + std::to_string(route_body_limit()) + " bytes"
             : "the request header exceeds 16384 bytes");
    const auto& header = parser_->get();
    started_ = std::chrono::steady_clock::now();
    method_ = std::string(header.method_string());
    target_ = std::string(header.target());
    return send(std::move(r), 11, false, "too_large");
  }
  if (ec.category() == beast::error_code(http::error::bad_version).category() &&
      ec != http::error::partial_message) {
    // A malformed request (bad request line, header or chunk): say so, then close.
    started_ = std::chrono::steady_clock::now();
    method_ = "-";
    target_ = "-";
    return send(api::error_response(400, "bad_request", "malformed HTTP request: " + ec.message()),
                11, false, "malformed");
  }
  if (ec) return;  // timeout, reset or a request cut short: drop the connection
  handle(parser_->release());
}

void Session::handle(http::request<http::string_body>&& req) {
  started_ = std::chrono::steady_clock::now();
  api::Request request;
  method_ = std::string(req.method_string());
  target_ = std::string(req.target());
  // HEAD is answered as GET without the body: same status and headers, Content-Length included.
  head_ = req.method() == http::verb::head;
  request.method = head_ ? "GET" : method_;
  std::string pattern = "unmatched";
  api::Response response;
  const auto hosts = req.equal_range(http::field::host);
  const auto host_lines = std::distance(hosts.first, hosts.second);
  if (!api::parse_target(target_, &request)) {
    response = api::error_response(
        400, "bad_request",
        "malformed request target: not an origin-form path, a bad %-escape, or not UTF-8");
  } else if (host_lines > 1 || (host_lines == 0 && req.version() >= 11)) {
    // RFC 9112 3.2: an HTTP/1.1 request has exactly one Host line.
    response = api::error_response(
        400, "bad_request",
        host_lines > 1 ? "more than one Host header" : "an HTTP/1.1 request needs a Host header",
        "Host");
  } else {
    request.body = std::move(req.body());
    request.content_type = std::string(req[http::field::content_type]);
    request.accept = std::string(req[http::field::accept]);
    request.authorization = std::string(req[http::field::authorization]);
    request.if_none_match = joined_lines(req, http::field::if_none_match);
    request.host = std::string(req[http::field::host]);
    request.origin = std::string(req[http::field::origin]);
    if (const auto key = req.find("Idempotency-Key"); key != req.end())
      request.idempotency_key = std::string(key->value());
    if (const api::Route* route = shared_.router.long_running_route(request))
      return compute(std::move(request), req, route->pattern);
    response = shared_.router.dispatch(request, &pattern);
    if (response.wait_until)
      return wait(std::move(request), *response.wait_until, pattern, req.version(),
                  req.keep_alive());
  }
  send(std::move(response), req.version(), req.keep_alive(), pattern);
}

void Session::send(api::Response&& response, unsigned version, bool keep_alive,
                   std::string_view pattern) {
  // Once stopping, every answer closes its connection (and says so).
  keep_alive = keep_alive && !shared_.stopping;
  wire_ = wire_header(response, version, keep_alive);
  record(response.status, response.body.size(), pattern);
  if (head_) response.body.clear();
  // A small body joins the header (one buffer); a large one is written from where the handler
  // built it (a second buffer of the same write), never copied.
  if (response.body.size() <= kInlineBodyBytes) {
    wire_.append(response.body);
    body_.clear();
  } else {
    body_ = std::move(response.body);
  }
  const std::array<net::const_buffer, 2> buffers{net::buffer(wire_), net::buffer(body_)};
  net::async_write(stream_, buffers,
                   beast::bind_front_handler(&Session::on_write, shared_from_this(), !keep_alive));
}

void Session::on_write(bool close, beast::error_code ec, std::size_t) {
  if (body_.capacity() > kInlineBodyBytes) std::string().swap(body_);  // a big answer's memory
  if (ec) return;
  if (close) return drain();
  do_read();
}

void Session::drain() {
  beast::error_code ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  stream_.expires_after(shared_.stopping ? kStopDrainTimeout : kDrainTimeout);
  scratch_.resize(64 * 1024);
  stream_.async_read_some(net::buffer(scratch_),
                          beast::bind_front_handler(&Session::on_drain, shared_from_this()));
}

void Session::on_drain(beast::error_code ec, std::size_t) {
  if (ec) return;
  stream_.async_read_some(net::buffer(scratch_),
                          beast::bind_front_handler(&Session::on_drain, shared_from_this()));
}

void Session::close_unless_busy_after(std::chrono::milliseconds grace) {
  grace_.expires_after(grace);
  grace_.async_wait([self = shared_from_this()](beast::error_code ec) {
    if (ec || self->busy_) return;
    self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    self->stream_.socket().close(ec);
  });
}

void Session::do_close() {
  beast::error_code ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
}

}  // namespace repose::server::http_detail
