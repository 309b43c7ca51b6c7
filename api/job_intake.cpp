#include "api/job_intake.hpp"

#include "api/error.hpp"
#include "api/query.hpp"

namespace repose::api {

const ParamDoc& force_field() {
  static const ParamDoc p{.name = "force",
                          .type = ParamType::kBoolean,
                          .description = "queue even when an identical spec was posted before",
                          .fallback = false};
  return p;
}

const ParamDoc& warm_start_field() {
  static const ParamDoc p{
      .name = "warm_start",
      .type = ParamType::kBoolean,
      .description = "rotate on from the flowing state of the nearest finished warm-start job of "
                     "the same branch (the same spec but mu_s, mu_r, rpm and the stopping "
                     "fields) instead of from the bed at rest, skipping the spin-up; the result's "
                     "warm_start_job_id names that job. Without one the job starts cold",
      .fallback = false};
  return p;
}

const ParamDoc& label_field() {
  static const ParamDoc p{
      .name = "label",
      .type = ParamType::kString,
      .description = "a campaign's name for the job (1-64 characters of A-Z a-z 0-9 . _ -), "
                     "returned with it and matched by GET /v1/jobs?label=; not part of the "
                     "job's identity: a post answered with an identical job keeps that job's own "
                     "label",
      .pattern = kLabelPattern};
  return p;
}

bool take_flag(nlohmann::json* body, const ParamDoc& flag) {
  bool value = flag.fallback.get<bool>();
  if (auto it = body->find(flag.name); it != body->end()) {
    if (!it->is_boolean())
      throw ApiError(400, "bad_request", flag.name + " must be true or false", flag.name);
    value = it->get<bool>();
    body->erase(flag.name);
  }
  return value;
}

std::string take_label(nlohmann::json* body) {
  auto it = body->find("label");
  if (it == body->end()) return {};
  if (!it->is_string()) throw ApiError(400, "bad_request", "label must be a string", "label");
  std::string label = checked_label(it->get<std::string>(), "label");
  body->erase("label");
  return label;
}

std::optional<service::IdempotencyKey> idempotency_key(const Request& request,
                                                       const std::string& scope,
                                                       const nlohmann::json& body) {
  if (!request.idempotency_key) return std::nullopt;
  const std::string& key = *request.idempotency_key;
  bool ok = !key.empty() && key.size() <= kMaxIdempotencyKeyChars;
  for (const char c : key) ok = ok && c > ' ' && c <= '~';
  if (!ok) {
    throw ApiError(400, "bad_request",
                   "Idempotency-Key must be 1-" + std::to_string(kMaxIdempotencyKeyChars) +
                       " visible ASCII characters (a UUID, say)",
                   "Idempotency-Key");
  }
  return service::IdempotencyKey{scope, key, body.dump()};
}

const std::string& idempotency_key_doc() {
  static const std::string doc =
      "An Idempotency-Key header (1-" + std::to_string(kMaxIdempotencyKeyChars) +
      " visible ASCII characters, e.g. a UUID) makes a retry safe: the same key with the same "
      "body (force included) answers 200 with what its first post created (same id, "
      "\"replayed\": true) and queues nothing; the same key with another body is 422 "
      "idempotency_key_reused. Keys are stored with the work they created and kept 24 h.";
  return doc;
}

const ParamDoc& idempotency_key_header() {
  static const ParamDoc p{.name = "Idempotency-Key",
                          .description = "makes a retry safe: the same key with the same body "
                                         "answers what its first post created (kept 24 h)",
                          .pattern = "^[!-~]{1,128}$"};
  return p;
}

}  // namespace repose::api
