// The answer cache of GET /v1/predict: an answer is a pure function of the request's decoded
// query (the parameters sorted by name: the normalized query) and of the model object that
// answers it (the preset's current one, or the pinned model_version), so an answer computed once
// is reused for the same normalized query while the same model answers. An entry holds that
// model (a shared_ptr: the object cannot be freed and its address reused while cached), and a
// lookup names the model answering now: after a refit swaps a preset's model, or for another
// pinned version, the entry does not match and the answer is computed anew. Only 200 answers
// are cached. Each thread has its own cache (256 slots, direct-mapped, an entry replacing the
// one in its slot; at most a few hundred KB per thread): no lock on the request's path.
// Thread-safe (per-thread state only).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "api/http_types.hpp"
#include "service/model_registry.hpp"

namespace repose::api {

// The normalized query: "name=value&" for each decoded parameter, in name order.
std::string normalized_query(const Request& request);

// The cached answer (body and ETag) of `key` computed with `model`, or nullopt.
std::optional<Response> cached_prediction(const std::string& key,
                                          const std::shared_ptr<const service::ActiveModel>& model);

// Remembers a 200 answer of `key` computed with `model` (its ETag is computed here once).
void remember_prediction(std::string key, std::shared_ptr<const service::ActiveModel> model,
                         const Response& answer);

}  // namespace repose::api
