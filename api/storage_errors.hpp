// The HTTP answer to a failure of the store (service/storage_errors.hpp) that a handler let through: the
// one place that maps the store's error types to statuses. Stateless; thread-safe.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "api/http_types.hpp"
#include "service/storage_errors.hpp"

namespace repose::api {

// 507 storage_full for service::StorageFull (reported to `log` as "<route>: <message>": an operator
// must free space) and 503 busy for service::StorageBusy (retryable; not logged), both saying that
// nothing was stored; nullopt for any other StorageError, which the caller answers as an
// internal error. `log` may be empty.
std::optional<Response> storage_error_response(const service::StorageError& e,
                                               const std::string& route,
                                               const std::function<void(const std::string&)>& log);

}  // namespace repose::api
