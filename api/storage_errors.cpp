#include "api/storage_errors.hpp"

#include "api/error.hpp"

namespace repose::api {

std::optional<Response> storage_error_response(const service::StorageError& e,
                                               const std::string& route,
                                               const std::function<void(const std::string&)>& log) {
  if (dynamic_cast<const service::StorageFull*>(&e)) {
    if (log) log(route + ": " + e.what());
    return error_response(507, "storage_full",
                          "the database disk is full; nothing was stored, retry once space is "
                          "freed");
  }
  if (dynamic_cast<const service::StorageBusy*>(&e))
    return error_response(503, "busy", "the database is busy; nothing was stored, retry");
  return std::nullopt;
}

}  // namespace repose::api
