// The body of POST /v1/predict read without a JSON tree: a scanner for exactly the batch's shape,
// {"preset":..,"model_version":..,"points":[{"mu_s":..,"mu_r":..,"rpm":..,"drum_diameter_m":..}]}
// (any key order, JSON whitespace), and one point object alone (a line of the NDJSON batch). It
// recognises only what it can read exactly as nlohmann::json reads it (plain strings without
// escapes, JSON numbers, each key once): on anything else it answers nullopt and the route reads
// the body with nlohmann::json, whose errors the API documents, so both paths give the same
// answer byte for byte (tests/api/batch_points_test.cpp). Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace repose::api {

// One point's values as written; a key absent (or null) is nullopt. Numbers as nlohmann::json
// reads them (an integer token as that integer: -0 is 0).
struct RawPoint {
  std::optional<double> mu_s, mu_r, rpm, drum_diameter_m;
};

struct RawBatch {
  std::optional<std::string> preset;
  std::optional<std::int64_t> model_version;
  std::vector<RawPoint> points;
};

// The JSON batch; nullopt when the body is anything the scanner does not read exactly (a
// covariate key, an escape, a duplicate key, a value of another type, more than max_points
// points, invalid JSON...).
std::optional<RawBatch> scan_json_batch(std::string_view body, std::size_t max_points);

// One point object filling all of `text` (JSON whitespace around it), as in scan_json_batch; the
// NDJSON batch's line. nullopt when the scanner does not read it exactly.
std::optional<RawPoint> scan_point(std::string_view text);

}  // namespace repose::api
