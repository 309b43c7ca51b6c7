#include "server/http_server.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/http.hpp>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <future>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <unordered_map>
#include <vector>

#include <sys/resource.h>

#include "api/error.hpp"
#include "server/http_wire.hpp"
#include "service/log.hpp"
#include "service/thread_priority.hpp"

namespace repose::server {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr auto kIdleTimeout = std::chrono::seconds(60);
constexpr auto kDrainTimeout = std::chrono::seconds(5);
constexpr auto kStopTimeout = std::chrono::seconds(10);      // for answers in flight at stop()
constexpr auto kStopDrainTimeout = std::chrono::seconds(1);  // a client's close, when stopping
constexpr auto kStopGrace = std::chrono::milliseconds(200);  // for a request on its way at stop()
constexpr auto kListenerStopTimeout = std::chrono::seconds(5);
// Bytes a client may send ahead (its next requests) while a long answer is computed and the
// session watches for the client hanging up; beyond them the watch ends.
constexpr std::size_t kMaxWatchBytes = 64 * 1024;

class Session;

// Open connections: past kMaxConnections (or the file-descriptor limit less kFdReserve, when that
// is lower) each new one makes idle connections close; past the cap + kConnectionsOverCap a new
// one gets a 503 and is closed. An accept that fails (no descriptor left) waits kAcceptBackoff.
constexpr std::size_t kMaxConnections = 1024;
constexpr std::size_t kFdReserve = 96;  // the database, the workers' files, logs, the backlog
constexpr std::size_t kConnectionsOverCap = 32;
constexpr std::size_t kIdleClosedAtOnce = 16;
constexpr auto kAcceptBackoff = std::chrono::milliseconds(50);

std::size_t connection_cap() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
    return kMaxConnections;
  const auto fds = static_cast<std::size_t>(limit.rlim_cur);
  const std::size_t usable = fds > 2 * (kFdReserve + kConnectionsOverCap)
                                 ? fds - kFdReserve - kConnectionsOverCap
                                 : fds / 2;
  return std::min(kMaxConnections, usable);
}

// Every line of a header a client may repeat, joined as one comma-separated list (RFC 9110 5.3).
std::string joined_lines(const http::request<http::string_body>& req, http::field field) {
  std::string out;
  for (auto [it, end] = req.equal_range(field); it != end; ++it) {
    if (!out.empty()) out += ", ";
    out += std::string(it->value());
  }
  return out;
}

// What the listener and every session share. The registry lets stop() reach open sessions (see
// Session::stop for what each then does).
struct Shared {
  Shared(const api::Router& r, api::Metrics& m, bool log)
      : router(r), metrics(m), log_requests(log) {}
  const api::Router& router;
  api::Metrics& metrics;
  bool log_requests;
  // Runs the routes that take seconds of CPU or a long write (Route::long_running), so no io
  // thread is held; its threads run at background priority (service/thread_priority.hpp).
  std::optional<net::thread_pool> compute;
  std::atomic<bool> stopping{false};
  // Requested by stop(): long-running work, running or queued, stops (each request's own
  // stop_source follows it through a std::stop_callback).
  std::stop_source shutdown;
  std::mutex mutex;
  std::unordered_map<const Session*, std::weak_ptr<Session>> sessions;
};

// One connection: reads a request, answers it, and reads the next while the client keeps the
// connection alive. Owned by the shared_ptrs held in its pending completion handlers; it is
// destroyed (and the socket closed) when no operation is pending any more.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, Shared& shared) : stream_(std::move(socket)), shared_(shared) {}
  ~Session() {
    std::lock_guard lock(shared_.mutex);
    shared_.sessions.erase(this);
  }

  void run() {
    {
      std::lock_guard lock(shared_.mutex);
      shared_.sessions.emplace(this, weak_from_this());
    }
    net::dispatch(stream_.get_executor(),
                  beast::bind_front_handler(&Session::do_read, shared_from_this()));
  }

  // The server is stopping: a connection being answered closes after its answer; one with part
  // of a request in hand reads the rest; an idle one gets kStopGrace for a request already on its
  // way (it is answered, then the connection closes), then is closed.
  void stop() {
    net::dispatch(stream_.get_executor(), [self = shared_from_this()] {
      if (self->busy_) return;
      beast::error_code ec;
      const bool arriving = self->buffer_.size() > 0 ||
                            (self->parser_ && self->parser_->got_some()) ||
                            self->stream_.socket().available(ec) > 0;
      if (!arriving) self->close_unless_busy_after(kStopGrace);
    });
  }

 private:
  void do_read() {
    busy_ = false;
    if (shared_.stopping) close_unless_busy_after(kStopGrace);
    parser_.emplace();
    parser_->body_limit(kMaxBodyBytes);
    parser_->header_limit(16 * 1024);
    stream_.expires_after(kIdleTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&Session::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    busy_ = true;
    if (ec == http::error::end_of_stream) return do_close();
    if (ec == http::error::body_limit || ec == http::error::header_limit) {
      const bool body = ec == http::error::body_limit;
      api::Response r = api::error_response(
          413, "too_large",
          body ? "the request body exceeds " + std::to_string(kMaxBodyBytes) + " bytes"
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
      return send(
          api::error_response(400, "bad_request", "malformed HTTP request: " + ec.message()), 11,
          false, "malformed");
    }
    if (ec) return;  // timeout, reset or a request cut short: drop the connection
    handle(parser_->release());
  }

  void handle(http::request<http::string_body>&& req) {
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
      if (const api::Route* route = shared_.router.long_running_route(request))
        return compute(std::move(request), req, route->pattern);
      response = shared_.router.dispatch(request, &pattern);
    }
    send(std::move(response), req.version(), req.keep_alive(), pattern);
  }

  // Answers on a compute thread, then writes the answer from the session's strand. The session
  // stays busy meanwhile, so stop() waits for the answer; the work guard keeps the io threads
  // running until it is written. Meanwhile a read stays pending on the socket (watch()): when
  // the client closes or resets the connection, the request's stop token is requested, so the
  // handler stops its work, and work still queued never starts. stop() requests it too; a
  // request not started then is answered 503 cancelled.
  void compute(api::Request&& request, const http::request<http::string_body>& req,
               const std::string& pattern) {
    stop_ = std::stop_source();
    gone_ = false;
    request.stop = stop_.get_token();
    watch();
    net::post(*shared_.compute,
              [self = shared_from_this(), work = net::make_work_guard(stream_.get_executor()),
               request = std::move(request), stop = stop_, pattern, version = req.version(),
               keep_alive = req.keep_alive()]() mutable {
                service::lower_this_thread_priority();
                std::optional<api::Response> response;
                {
                  const std::stop_callback on_shutdown(self->shared_.shutdown.get_token(),
                                                       [&stop] { stop.request_stop(); });
                  if (!stop.stop_requested()) response = self->shared_.router.dispatch(request);
                }
                net::post(self->stream_.get_executor(),
                          [self, work = std::move(work), response = std::move(response), pattern,
                           version, keep_alive]() mutable {
                            self->on_computed(std::move(response), pattern, version, keep_alive);
                          });
              });
  }

  // Reads what the client sends while its answer is computed (kept for the next request), to
  // notice it hanging up.
  void watch() {
    if (buffer_.size() >= kMaxWatchBytes) return;
    watching_ = true;
    stream_.expires_never();
    stream_.async_read_some(buffer_.prepare(kMaxWatchBytes - buffer_.size()),
                            beast::bind_front_handler(&Session::on_watch, shared_from_this()));
  }

  void on_watch(beast::error_code ec, std::size_t n) {
    watching_ = false;
    if (!ec) buffer_.commit(n);
    if (answer_) return send_answer();  // the read was cancelled for it, or data came meanwhile
    if (!ec) return watch();
    // The client closed (a half-close counts: it can send nothing more) or reset the connection.
    gone_ = true;
    stop_.request_stop();
  }

  // Nobody waits for an answer not computed (nullopt) unless the server is stopping.
  void on_computed(std::optional<api::Response>&& response, const std::string& pattern,
                   unsigned version, bool keep_alive) {
    if (gone_) {
      // Nothing else is pending: the session ends here and the socket closes.
      record(499, 0, pattern, " (client gone)");
      return;
    }
    if (!response)
      response = api::error_response(503, "cancelled",
                                     "the server is stopping: the request was not started; "
                                     "nothing was stored, retry");
    answer_ = Answer{std::move(*response), pattern, version, keep_alive};
    if (!watching_) return send_answer();
    beast::error_code ignored;
    stream_.socket().cancel(ignored);  // on_watch then sends it
  }

  void send_answer() {
    Answer a = std::move(*answer_);
    answer_.reset();
    stream_.expires_after(kIdleTimeout);
    send(std::move(a.response), a.version, a.keep_alive, a.pattern);
  }

  // One line in the log and the metrics per answer (status 499: the client hung up first).
  void record(int status, std::size_t body_bytes, const std::string& pattern,
              const char* note = "") {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    shared_.metrics.record(method_, pattern, status, seconds);
    if (shared_.log_requests) {
      // "http GET /v1/jobs/1 200 812B 0.410ms": to_chars, not printf (the request hot path).
      std::string line;
      line.reserve(48 + method_.size() + target_.size() + std::strlen(note));
      line.append("http ").append(method_).append(" ").append(target_).append(" ");
      char number[32];
      const auto put = [&](auto... value) {
        const auto [end, ec] = std::to_chars(number, number + sizeof number, value...);
        line.append(number, ec == std::errc() ? end : number);
      };
      put(status);
      line += ' ';
      put(body_bytes);
      line += "B ";
      put(seconds * 1e3, std::chars_format::fixed, 3);
      line.append("ms").append(note);
      service::log_request_line(line);
    }
  }

  void send(api::Response&& response, unsigned version, bool keep_alive,
            const std::string& pattern) {
    // Once stopping, every answer closes its connection (and says so).
    keep_alive = keep_alive && !shared_.stopping;
    wire_ = wire_response(response, version, keep_alive, head_);  // one buffer, one write
    record(response.status, response.body.size(), pattern);
    net::async_write(
        stream_, net::buffer(wire_),
        beast::bind_front_handler(&Session::on_write, shared_from_this(), !keep_alive));
  }

  // An answer that promised keep-alive is followed by a read even when the server began stopping
  // meanwhile: the client may already have sent its next request (do_read gives it kStopGrace).
  void on_write(bool close, beast::error_code ec, std::size_t) {
    if (ec) return;
    if (close) return drain();
    do_read();
  }

  // After an early answer (413), stop sending and read what the client still sends until it
  // closes, so the kernel does not reset the connection before the client has read the answer.
  void drain() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(shared_.stopping ? kStopDrainTimeout : kDrainTimeout);
    scratch_.resize(64 * 1024);
    stream_.async_read_some(net::buffer(scratch_),
                            beast::bind_front_handler(&Session::on_drain, shared_from_this()));
  }

  void on_drain(beast::error_code ec, std::size_t) {
    if (ec) return;
    stream_.async_read_some(net::buffer(scratch_),
                            beast::bind_front_handler(&Session::on_drain, shared_from_this()));
  }

  void close_unless_busy_after(std::chrono::milliseconds grace) {
    grace_.expires_after(grace);
    grace_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec || self->busy_) return;
      self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
      self->stream_.socket().close(ec);
    });
  }

  void do_close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  // A computed answer waiting for the watch read to end.
  struct Answer {
    api::Response response;
    std::string pattern;
    unsigned version;
    bool keep_alive;
  };

  beast::tcp_stream stream_;
  net::steady_timer grace_{stream_.get_executor()};  // closes an idle connection when stopping
  Shared& shared_;
  bool busy_ = false;  // between a complete read and the end of its answer (strand-only)
  bool head_ = false;  // the request being answered is a HEAD (strand-only)
  // While a long-running answer is computed (strand-only): its stop source, whether the watch
  // read is pending, whether the client hung up, and the answer once computed.
  std::stop_source stop_;
  bool watching_ = false;
  bool gone_ = false;
  std::optional<Answer> answer_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::string wire_;  // the answer being written (server/http_wire.hpp)
  std::vector<char> scratch_;
  std::chrono::steady_clock::time_point started_;
  std::string method_, target_;
};

// Accepts connections and starts one Session per connection, each on its own strand.
class Listener : public std::enable_shared_from_this<Listener> {
 public:
  Listener(net::io_context& ioc, const tcp::endpoint& endpoint, Shared& shared)
      : ioc_(ioc), acceptor_(net::make_strand(ioc)), shared_(shared) {
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(net::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(net::socket_base::max_listen_connections);
  }

  std::uint16_t port() const { return acceptor_.local_endpoint().port(); }

  void run() { do_accept(); }

  // Stops accepting. Connections already waiting in the backlog (a request may be on its way on
  // them) are accepted first, so that they are answered rather than reset. Returns when the
  // acceptor is closed, or after `timeout` when every io thread stays busy.
  void stop(std::chrono::seconds timeout) {
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> closed = done->get_future();
    net::post(acceptor_.get_executor(), [self = shared_from_this(), done] {
      beast::error_code ec;
      self->acceptor_.non_blocking(true, ec);
      while (!ec) {
        tcp::socket socket(net::make_strand(self->ioc_));
        self->acceptor_.accept(socket, ec);
        if (!ec) self->start_session(std::move(socket));
      }
      self->acceptor_.close(ec);
      done->set_value();
    });
    closed.wait_for(timeout);
  }

 private:
  void do_accept() {
    if (!acceptor_.is_open()) return;
    acceptor_.async_accept(net::make_strand(ioc_),
                           beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
  }

  void on_accept(beast::error_code ec, tcp::socket socket) {
    if (!ec) {
      // Also once stop() has closed the acceptor: a connection accepted just before is answered
      // like any other (its request may be on its way); dropping the socket would reset it.
      start_session(std::move(socket));
      return do_accept();
    }
    if (!acceptor_.is_open()) return;
    // Out of file descriptors (or memory): the connection stays in the backlog and accepting
    // again at once fails again, so free idle connections and wait before the next try.
    close_idle_sessions();
    backoff_.expires_after(kAcceptBackoff);
    backoff_.async_wait([self = shared_from_this()](beast::error_code) { self->do_accept(); });
  }


  void start_session(tcp::socket socket) {
    const std::size_t open = open_sessions();
    if (open >= connection_cap_) close_idle_sessions();
    if (open >= connection_cap_ + kConnectionsOverCap) return refuse(std::move(socket));
    beast::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
    std::make_shared<Session>(std::move(socket), shared_)->run();
  }

  std::size_t open_sessions() {
    std::lock_guard lock(shared_.mutex);
    return shared_.sessions.size();
  }

  // Asks some open connections to close if idle (Session::stop: one between requests closes
  // after kStopGrace; one being answered, or with a request arriving, stays).
  void close_idle_sessions() {
    std::vector<std::shared_ptr<Session>> some;
    {
      std::lock_guard lock(shared_.mutex);
      for (auto& [key, weak] : shared_.sessions) {
        if (some.size() == kIdleClosedAtOnce) break;
        if (auto session = weak.lock()) some.push_back(std::move(session));
      }
    }
    for (auto& session : some) session->stop();
  }

  // Far over the cap: a short 503 without reading the request, then the connection is closed.
  static void refuse(tcp::socket socket) {
    static const std::string answer = [] {
      const std::string body =
          "{\"error\":{\"code\":\"busy\",\"field\":null,\"message\":\"too many open "
          "connections; retry in a second\"}}";
      return "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\n"
             "Retry-After: 1\r\nConnection: close\r\nContent-Length: " +
             std::to_string(body.size()) + "\r\n\r\n" + body;
    }();
    beast::error_code ec;
    socket.non_blocking(true, ec);
    socket.write_some(net::buffer(answer), ec);
    socket.shutdown(tcp::socket::shutdown_both, ec);
    socket.close(ec);
  }

  net::io_context& ioc_;
  tcp::acceptor acceptor_;
  Shared& shared_;
  net::steady_timer backoff_{acceptor_.get_executor()};
  const std::size_t connection_cap_ = connection_cap();
};

}  // namespace

struct HttpServer::Impl {
  Impl(const api::Router& router, api::Metrics& metrics, bool log_requests)
      : shared{router, metrics, log_requests} {}
  Shared shared;
  std::optional<net::io_context> ioc;
  std::shared_ptr<Listener> listener;
  std::vector<std::thread> threads;
};

HttpServer::HttpServer(const api::Router& router, api::Metrics& metrics, bool log_requests)
    : impl_(std::make_unique<Impl>(router, metrics, log_requests)) {}

HttpServer::~HttpServer() {
  stop();
}

void HttpServer::start(const std::string& host, std::uint16_t port, int threads) {
  threads = std::max(1, threads);
  impl_->ioc.emplace(threads);
  impl_->shared.compute.emplace(threads);
  const tcp::endpoint endpoint(net::ip::make_address(host), port);
  impl_->listener = std::make_shared<Listener>(*impl_->ioc, endpoint, impl_->shared);
  impl_->listener->run();
  for (int i = 0; i < threads; ++i) {
    impl_->threads.emplace_back([this] { impl_->ioc->run(); });
  }
}

std::uint16_t HttpServer::port() const {
  return impl_->listener ? impl_->listener->port() : 0;
}

void HttpServer::stop() {
  if (!impl_->ioc) return;
  // Drain: no new connections; idle ones closed after a short grace; requests being answered,
  // or arriving on connections already made, get their answer.
  impl_->shared.stopping = true;
  impl_->shared.shutdown.request_stop();  // long-running work stops within one fit
  if (impl_->listener) impl_->listener->stop(kListenerStopTimeout);
  std::vector<std::shared_ptr<Session>> open;
  {
    std::lock_guard lock(impl_->shared.mutex);
    for (auto& [key, weak] : impl_->shared.sessions) {
      if (auto session = weak.lock()) open.push_back(std::move(session));
    }
  }
  for (auto& session : open) session->stop();
  open.clear();
  const auto deadline = std::chrono::steady_clock::now() + kStopTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard lock(impl_->shared.mutex);
      if (impl_->shared.sessions.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  impl_->ioc->stop();
  for (auto& t : impl_->threads) t.join();
  impl_->threads.clear();
  impl_->shared.compute->join();
  impl_->shared.compute.reset();
  impl_->listener.reset();
  impl_->ioc.reset();
}

}  // namespace repose::server
