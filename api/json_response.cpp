#include "api/json_response.hpp"

namespace repose::api {

std::string json_text(const nlohmann::json& value) {
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Response json_response(int status, const nlohmann::json& body) {
  Response r;
  r.status = status;
  r.body = json_text(body);
  return r;
}

}  // namespace repose::api
