#include "server/http_server.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>

#include <algorithm>
#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <malloc.h>
#include <sys/resource.h>

#include "server/http_session.hpp"

namespace repose::server {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using http_detail::Session;
using http_detail::Shared;
using http_detail::Socket;

constexpr auto kStopTimeout = std::chrono::seconds(10);  // for answers in flight at stop()
constexpr auto kListenerStopTimeout = std::chrono::seconds(5);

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

// Accepts connections and starts one Session per connection, each on its own strand. Every io
// thread runs the one io_context, so a session whose thread is preempted (a loaded machine) is
// taken up by another. One io_context per thread (no strand) ran fewer instructions but had a p99
// above nginx's at 64 connections on a loaded machine (docs/wire-speed.md).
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
        Socket socket(self->next_executor());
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
    acceptor_.async_accept(next_executor(),
                           beast::bind_front_handler(&Listener::on_accept, shared_from_this()));
  }

  // The next session's strand.
  http_detail::Executor next_executor() { return net::make_strand(ioc_.get_executor()); }

  void on_accept(beast::error_code ec, Socket socket) {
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

  void start_session(Socket socket) {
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
  static void refuse(Socket socket) {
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

// A large answer (a 10 000-point batch is 2.6 MB, an NDJSON one up to 30 MB) would otherwise get
// fresh pages from the kernel every time: glibc gives a freed block of that size back (an io
// thread's arena shrinks with madvise), and faulting the next one in took a quarter of such a
// request's time. Blocks up to 32 MiB come from the heap, and up to 64 MiB freed stays with the
// process for the next answer. Process-wide, set once.
void keep_freed_memory() {
  static const bool once = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    return true;
  }();
  (void)once;
}

}  // namespace

struct HttpServer::Impl {
  Impl(const api::Router& router, api::Metrics& metrics, bool log_requests)
      : shared{router, metrics, log_requests, kMaxBodyBytes} {}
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
  keep_freed_memory();
  impl_->shared.largest_body = Shared::largest_body_of(impl_->shared.router, kMaxBodyBytes);
  impl_->ioc.emplace(threads);
  impl_->shared.compute.emplace(threads);
  const tcp::endpoint endpoint(net::ip::make_address(host), port);
  impl_->listener = std::make_shared<Listener>(*impl_->ioc, endpoint, impl_->shared);
  impl_->listener->run();
  for (int i = 0; i < threads; ++i) {
    impl_->threads.emplace_back([this] { impl_->ioc->run(); });
  }
}

void HttpServer::set_job_events(service::JobEvents* events) {
  impl_->shared.job_events = events;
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
