#include "api/error.hpp"

#include <nlohmann/json.hpp>

namespace repose::api {

Response error_response(int status, const std::string& code, const std::string& message,
                        const std::string& field) {
  nlohmann::json e = {{"code", code}, {"message", message}};
  e["field"] = field.empty() ? nlohmann::json(nullptr) : nlohmann::json(field);
  Response r;
  r.status = status;
  r.body = nlohmann::json{{"error", e}}.dump();
  return r;
}

}  // namespace repose::api
