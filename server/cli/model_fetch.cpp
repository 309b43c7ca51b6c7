#include "server/cli/model_fetch.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <stdexcept>

namespace repose::cli {

namespace beast = boost::beast;
namespace http = beast::http;
using tcp = boost::asio::ip::tcp;

namespace {

struct Url {
  std::string host, port, target;
};

Url parse_url(const std::string& url) {
  const std::string rest = url.substr(7);  // after "http://"
  const std::size_t slash = rest.find('/');
  const std::string authority = rest.substr(0, slash);
  Url u;
  u.target = slash == std::string::npos ? "/" : rest.substr(slash);
  const std::size_t colon = authority.rfind(':');
  u.host = authority.substr(0, colon);
  u.port = colon == std::string::npos ? "80" : authority.substr(colon + 1);
  if (u.host.empty() || u.port.empty())
    throw std::runtime_error(url + ": expected http://HOST[:PORT]/PATH");
  return u;
}

}  // namespace

bool is_http_url(const std::string& s) {
  return s.rfind("http://", 0) == 0;
}

std::string http_get(const std::string& url, std::chrono::milliseconds timeout) {
  const Url u = parse_url(url);
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  http::request<http::empty_body> req{http::verb::get, u.target, 11};
  req.set(http::field::host, u.host);
  req.set(http::field::accept, "application/json");
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  beast::error_code failure;
  const char* step = "resolve";
  auto fail = [&](const char* what, beast::error_code ec) {
    step = what;
    failure = ec;
  };
  tcp::resolver resolver(ioc);
  stream.expires_after(timeout);
  resolver.async_resolve(u.host, u.port, [&](beast::error_code ec, tcp::resolver::results_type r) {
    if (ec) return fail("resolve", ec);
    stream.async_connect(r, [&](beast::error_code ec, const tcp::endpoint&) {
      if (ec) return fail("connect", ec);
      http::async_write(stream, req, [&](beast::error_code ec, std::size_t) {
        if (ec) return fail("send", ec);
        http::async_read(stream, buffer, res, [&](beast::error_code ec, std::size_t) {
          if (ec) fail("read", ec);
        });
      });
    });
  });
  ioc.run();
  if (failure) {
    const bool timed_out = failure == beast::error::timeout;
    throw std::runtime_error(url + ": cannot " + step + " " + u.host + ":" + u.port + " (" +
                             (timed_out ? "timed out" : failure.message()) + ")");
  }
  if (res.result() != http::status::ok)
    throw std::runtime_error(url + ": HTTP " + std::to_string(res.result_int()) + ": " +
                             res.body());
  return res.body();
}

}  // namespace repose::cli
