// The long-polls of a Session (http_session.hpp): a request whose handler said "not yet"
// (api::Response::wait_until) is asked again on the session's strand when a job ends, when its
// deadline comes, or when the server stops, and holds no thread meanwhile.
#include <boost/asio/post.hpp>

#include "server/http_session.hpp"

namespace repose::server::http_detail {

void Session::wait(api::Request&& request, std::chrono::steady_clock::time_point until,
                   const std::string& pattern, unsigned version, bool keep_alive) {
  gone_ = false;
  request.wait_deadline = until;
  waiting_ = Waiting{std::move(request), pattern, version, keep_alive};
  const auto again = [weak = weak_from_this()] {
    if (auto self = weak.lock()) net::post(self->stream_.get_executor(), [self] { self->wake(); });
  };
  if (shared_.job_events) listener_ = shared_.job_events->listen(again);
  wait_timer_.expires_at(until);
  wait_timer_.async_wait([self = shared_from_this()](beast::error_code) { self->wake(); });
  again();  // a job that ended before the listener was registered
  watch();
}

void Session::wake() {
  if (!waiting_) return;  // answered already (a late timer or event)
  if (gone_) {
    const std::string pattern = waiting_->pattern;
    end_wait();
    record(499, 0, pattern, " (client gone)");
    return;
  }
  api::Response response = shared_.router.dispatch(waiting_->request);
  if (response.wait_until) return;  // not yet: the timer and the listener stay
  Waiting done = std::move(*waiting_);
  end_wait();
  on_computed(std::move(response), done.pattern, done.version, done.keep_alive);
}

void Session::end_wait() {
  waiting_.reset();
  if (shared_.job_events && listener_) shared_.job_events->forget(listener_);
  listener_ = 0;
  wait_timer_.cancel();
}

}  // namespace repose::server::http_detail
