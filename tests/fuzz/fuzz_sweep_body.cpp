// libFuzzer target: the bytes as the body of POST /v1/sweeps (api/job_routes.cpp post_sweep),
// dispatched through the full route table of `repose serve` over a fresh store (fuzz_service.hpp).
// Every answer is checked (never 500, JSON when it says JSON, serialisable); a sweep that is
// accepted (202) is read back with GET /v1/sweeps/{id} and GET /v1/jobs/{first job}, which must
// answer 200 with JSON: what was stored renders. No worker runs, so no job is ever simulated.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_service.hpp"

namespace {

using namespace repose;

api::Response call(fuzz::Service& service, const std::string& method, const std::string& target,
                   const std::string& body = {}) {
  api::Request request;
  request.method = method;
  if (!api::parse_target(target, &request)) fuzz::fail("parse_target refused " + target);
  request.body = body;
  request.content_type = "application/json";
  std::string pattern;
  api::Response response = service.router.dispatch(request, &pattern);
  fuzz::check_response(service, fuzz::describe(request), response);
  return response;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Service& service = fuzz::fixture().next_input();
  const std::string body(reinterpret_cast<const char*>(data), size);
  const api::Response r = call(service, "POST", "/v1/sweeps", body);
  if (r.status != 202) return 0;
  const auto answer = nlohmann::json::parse(r.body);
  if (!answer.contains("id") || !answer["id"].is_number_integer() || !answer.contains("job_ids") ||
      !answer["job_ids"].is_array() || answer["job_ids"].empty())
    fuzz::fail("202 without an id and job ids: " + fuzz::excerpt(r.body));
  const auto id = answer["id"].get<std::int64_t>();
  const api::Response sweep = call(service, "GET", "/v1/sweeps/" + std::to_string(id));
  if (sweep.status != 200)
    fuzz::fail("GET /v1/sweeps/" + std::to_string(id) + " after 202: " + fuzz::excerpt(sweep.body));
  const auto job = answer["job_ids"][0].get<std::int64_t>();
  const api::Response first = call(service, "GET", "/v1/jobs/" + std::to_string(job));
  if (first.status != 200)
    fuzz::fail("GET /v1/jobs/" + std::to_string(job) + " after 202: " + fuzz::excerpt(first.body));
  return 0;
}
