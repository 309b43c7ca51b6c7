#include "api/error_codes.hpp"

namespace repose::api {

const std::vector<ErrorCode>& error_codes() {
  static const std::vector<ErrorCode> table = {
      {"bad_json", 400, "the body is not a JSON object (or nests too deep, or holds a NUL)"},
      {"bad_request", 400, "a field or parameter is missing, mistyped or malformed"},
      {"unknown_field", 400, "a field or query parameter the route does not take"},
      {"invalid_spec", 400, "a job spec field of the wrong type"},
      {"bad_csv", 400, "a CSV body that cannot be read (the message names line and column)"},
      {"bad_measurements", 400, "a measured dataset that breaks its rules"},
      {"unauthorized", 401, "this server needs a bearer token on mutating requests"},
      {"cross_origin", 403, "a mutating request from another site's page"},
      {"host_not_allowed", 403, "a Host that is not one of a loopback server's names"},
      {"not_found", 404, "no such route, job, sweep, model version or dataset"},
      {"method_not_allowed", 405, "the path exists, the method does not"},
      {"conflict", 409, "the name exists already, or the job has finished"},
      {"too_large", 413, "a body or header beyond the server's limits"},
      {"unsupported_media_type", 415, "a body in a media type the route does not document"},
      {"out_of_range", 422, "a value outside its allowed range or values (named in the message)"},
      {"too_costly", 422, "a job or diagnosis beyond the server's cost limits"},
      {"too_many_rows", 422, "an import of more rows than one request may store"},
      {"not_physical", 422, "no angle of repose there: Fr >= 1, or the model leaves (0, 90) deg"},
      {"no_effect", 422,
       "an extension with nothing to adopt: no effect supported and no refit that predicts "
       "better"},
      {"idempotency_key_reused", 422,
       "an Idempotency-Key sent again with another request than the one it first came with"},
      {"internal", 500, "an unexpected failure, logged under the reference in the message"},
      {"busy", 503, "the database is busy; nothing was stored, retry"},
      {"cancelled", 503, "long work stopped: its client left or the server is stopping"},
      {"storage_full", 507, "the disk is full; nothing was stored"},
  };
  return table;
}

std::vector<std::string> error_code_names() {
  std::vector<std::string> names;
  for (const ErrorCode& e : error_codes()) names.emplace_back(e.code);
  return names;
}

}  // namespace repose::api
