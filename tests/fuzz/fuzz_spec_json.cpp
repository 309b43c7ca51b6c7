// libFuzzer target: the one spec parser (spec/spec_json.hpp), as POST /v1/jobs and `repose run`
// use it. The bytes are parsed by nlohmann::json without exceptions; a document spec_from_json
// accepts must pass validate_spec, and its spec_to_json must be accepted again, both as a value
// and after a round trip through text (as a stored job's spec_json is read back), to the same
// spec_hash. A rejection must carry a message that serialises as JSON (it becomes an error body).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

#include "spec/spec_hash.hpp"
#include "spec/spec_json.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace repose;

namespace {

void check_round_trip(const nlohmann::json& doc, const engine::DrumSpec& spec,
                      const std::string& how) {
  engine::DrumSpec again;
  if (auto error = spec::spec_from_json(doc, &again))
    fuzz::fail("spec_to_json (" + how + ") is refused: " + error->field + ": " + error->message +
               "; document " + fuzz::excerpt(doc.dump(), 2000));
  if (spec::spec_hash(again) != spec::spec_hash(spec))
    fuzz::fail("spec_hash changes over a round trip (" + how + "): " +
               fuzz::excerpt(spec::spec_to_json(spec).dump(), 2000) + " vs " +
               fuzz::excerpt(spec::spec_to_json(again).dump(), 2000));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr, false);
  if (doc.is_discarded()) return 0;
  engine::DrumSpec spec;
  if (auto error = spec::spec_from_json(doc, &spec)) {
    // As service::new_job turns it into a refusal, then an error body; throws (a crash) if it is not valid UTF-8.
    (void)nlohmann::json{{"field", error->field}, {"message", error->message}}.dump();
    return 0;
  }
  if (auto error = spec::validate_spec(spec))
    fuzz::fail("spec_from_json accepted a spec validate_spec refuses: " + error->message);
  const nlohmann::json out = spec::spec_to_json(spec);
  check_round_trip(out, spec, "value");
  check_round_trip(nlohmann::json::parse(out.dump()), spec, "text");
  return 0;
}
