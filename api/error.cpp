#include "api/error.hpp"

#include "api/json_response.hpp"

namespace repose::api {

Response error_response(int status, const std::string& code, const std::string& message,
                        const std::string& field) {
  nlohmann::json e = {{"code", code}, {"message", message}};
  e["field"] = field.empty() ? nlohmann::json(nullptr) : nlohmann::json(field);
  return json_response(status, nlohmann::json{{"error", e}});
}

}  // namespace repose::api
