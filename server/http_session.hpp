// One HTTP connection of the HttpServer (http_server.hpp) and what every connection shares with
// the listener. Internal to the server: http_server.cpp creates the sessions; a Session reads one
// request at a time, routes it (long-running routes on the compute pool), writes the answer, logs
// one line and records metrics. A Session runs on its own strand of the server's io_context (any
// io thread may run its next handler, never two at once); Shared is shared by the listener,
// every session and HttpServer::stop() under its mutex.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "api/metrics.hpp"
#include "api/router.hpp"
#include "service/job_events.hpp"

namespace repose::server::http_detail {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;
// A session's executor: a strand of the io_context's executor, not type-erased.
using Executor = net::strand<net::io_context::executor_type>;
using Stream = beast::basic_stream<tcp, Executor>;
using Socket = Stream::socket_type;
using Timer = net::basic_waitable_timer<std::chrono::steady_clock,
                                        net::wait_traits<std::chrono::steady_clock>, Executor>;

// How long a connection waits for a request, and an answer's write for the client.
inline constexpr auto kIdleTimeout = std::chrono::seconds(60);

class Session;

// What the listener and every session share. The registry lets stop() reach open sessions (see
// Session::stop for what each then does).
struct Shared {
  Shared(const api::Router& r, api::Metrics& m, bool log, std::size_t default_body)
      : router(r), metrics(m), log_requests(log), largest_body(largest_body_of(r, default_body)) {}
  // The longest body any route takes (the limit while a request's header is read).
  static std::size_t largest_body_of(const api::Router& r, std::size_t default_body) {
    std::size_t most = default_body;
    for (const api::Route& route : r.routes())
      for (const api::Content& c : route.doc.body) most = std::max(most, c.max_body_bytes);
    return most;
  }
  const api::Router& router;
  api::Metrics& metrics;
  bool log_requests;
  std::size_t largest_body;
  // Runs the routes that take seconds of CPU or a long write (Route::long_running), so no io
  // thread is held; its threads run at background priority (service/thread_priority.hpp).
  std::optional<net::thread_pool> compute;
  std::atomic<bool> stopping{false};
  // Requested by stop(): long-running work, running or queued, stops (each request's own
  // stop_source follows it through a std::stop_callback).
  std::stop_source shutdown;
  // Tells waiting long-polls (Session::wait) that a job ended; none: they wait for their deadline.
  service::JobEvents* job_events = nullptr;
  std::mutex mutex;
  std::unordered_map<const Session*, std::weak_ptr<Session>> sessions;
};

// One connection: reads a request, answers it, and reads the next while the client keeps the
// connection alive. Owned by the shared_ptrs held in its pending completion handlers; it is
// destroyed (and the socket closed) when no operation is pending any more.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(Socket&& socket, Shared& shared) : stream_(std::move(socket)), shared_(shared) {}
  ~Session();
  void run();

  // The server is stopping: a connection being answered closes after its answer; one with part
  // of a request in hand reads the rest; an idle one gets kStopGrace for a request already on its
  // way (it is answered, then the connection closes), then is closed.
  void stop();

 private:
  // Reads the header first, then the body up to its route's limit (Router::body_limit).
  void do_read();
  void on_header(beast::error_code ec, std::size_t n);
  void on_read(beast::error_code ec, std::size_t);
  std::size_t route_body_limit() const;  // of the request whose header is read
  void handle(http::request<http::string_body>&& req);

  // Answers on a compute thread, then writes the answer from the session's strand. The session
  // stays busy meanwhile, so stop() waits for the answer; the work guard keeps the io threads
  // running until it is written. Meanwhile a read stays pending on the socket (watch()): when
  // the client closes or resets the connection, the request's stop token is requested, so the
  // handler stops its work, and work still queued never starts. stop() requests it too; a
  // request not started then is answered 503 cancelled.
  void compute(api::Request&& request, const http::request<http::string_body>& req,
               const std::string& pattern);

  // A long-poll (api::Response::wait_until): no thread is held; the request is asked again on the
  // strand when a job ends (Shared::job_events), at its deadline, or at once when the server
  // stops, until it answers. A watch read notices the client hanging up: the wait ends there
  // (logged 499), its listener and timer with it (http_session_wait.cpp).
  void wait(api::Request&& request, std::chrono::steady_clock::time_point until,
            const std::string& pattern, unsigned version, bool keep_alive);
  void wake();
  void end_wait();

  // Reads what the client sends while its answer is computed (kept for the next request), to
  // notice it hanging up.
  void watch();
  void on_watch(beast::error_code ec, std::size_t n);

  // Nobody waits for an answer not computed (nullopt) unless the server is stopping.
  void on_computed(std::optional<api::Response>&& response, const std::string& pattern,
                   unsigned version, bool keep_alive);
  void send_answer();

  // One line in the log and the metrics per answer (status 499: the client hung up first).
  void record(int status, std::size_t body_bytes, std::string_view pattern,
              const char* note = "");
  void send(api::Response&& response, unsigned version, bool keep_alive, std::string_view pattern);

  // An answer that promised keep-alive is followed by a read even when the server began stopping
  // meanwhile: the client may already have sent its next request (do_read gives it kStopGrace).
  void on_write(bool close, beast::error_code ec, std::size_t);

  // After an early answer (413), stop sending and read what the client still sends until it
  // closes, so the kernel does not reset the connection before the client has read the answer.
  void drain();
  void on_drain(beast::error_code ec, std::size_t);
  void close_unless_busy_after(std::chrono::milliseconds grace);
  void do_close();

  // A computed answer waiting for the watch read to end.
  struct Answer {
    api::Response response;
    std::string pattern;
    unsigned version;
    bool keep_alive;
  };

  Stream stream_;
  Timer grace_{stream_.get_executor()};  // closes an idle connection when stopping
  Shared& shared_;
  bool busy_ = false;  // between a complete read and the end of its answer (strand-only)
  bool head_ = false;  // the request being answered is a HEAD (strand-only)
  // While a long-running answer is computed (strand-only): its stop source, whether the watch
  // read is pending, whether the client hung up, and the answer once computed.
  std::stop_source stop_;
  bool watching_ = false;
  bool gone_ = false;
  std::optional<Answer> answer_;
  // The long-poll being waited for (strand-only): its request and how it is to be answered.
  struct Waiting {
    api::Request request;
    std::string pattern;
    unsigned version;
    bool keep_alive;
  };
  std::optional<Waiting> waiting_;
  std::uint64_t listener_ = 0;  // in shared_.job_events while waiting
  net::steady_timer wait_timer_{stream_.get_executor()};
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::string wire_;  // the answer's header (and small body) being written (server/http_wire.hpp)
  std::string body_;  // a large answer's body being written
  std::vector<char> scratch_;
  std::chrono::steady_clock::time_point started_;
  std::string method_, target_;
};

}  // namespace repose::server::http_detail
