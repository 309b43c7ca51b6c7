// The long-running answers of a Session (http_session.hpp): computed on the compute pool while
// a read watches for the client hanging up, then written from the session's strand. The rest of
// the request path, which every answer takes, is in http_session.cpp.
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>

#include "api/error.hpp"
#include "server/http_session.hpp"
#include "service/thread_priority.hpp"

namespace repose::server::http_detail {
namespace {

// Bytes a client may send ahead (its next requests) while a long answer is computed and the
// session watches for the client hanging up; beyond them the watch ends.
constexpr std::size_t kMaxWatchBytes = 64 * 1024;

}  // namespace

void Session::compute(api::Request&& request, const http::request<http::string_body>& req,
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

void Session::watch() {
  if (buffer_.size() >= kMaxWatchBytes) return;
  watching_ = true;
  stream_.expires_never();
  stream_.async_read_some(buffer_.prepare(kMaxWatchBytes - buffer_.size()),
                          beast::bind_front_handler(&Session::on_watch, shared_from_this()));
}

void Session::on_watch(beast::error_code ec, std::size_t n) {
  watching_ = false;
  if (!ec) buffer_.commit(n);
  if (answer_) return send_answer();  // the read was cancelled for it, or data came meanwhile
  if (!ec) return watch();
  // The client closed (a half-close counts: it can send nothing more) or reset the connection.
  gone_ = true;
  stop_.request_stop();
  if (waiting_) wake();  // a long-poll ends here
}

void Session::on_computed(std::optional<api::Response>&& response, const std::string& pattern,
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

void Session::send_answer() {
  Answer a = std::move(*answer_);
  answer_.reset();
  stream_.expires_after(kIdleTimeout);
  send(std::move(a.response), a.version, a.keep_alive, a.pattern);
}

}  // namespace repose::server::http_detail
