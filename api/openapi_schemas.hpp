// The named schemas of the OpenAPI document's components/schemas: the body of every 2xx JSON
// response, each written once next to the writer it describes (job_schemas.cpp for job_json.cpp
// and the job/result routes, model_schemas.cpp for the model routes and model_json, and
// diagnosis_schemas.cpp for the closed-loop routes), the job spec from the field table (api/spec_schema.hpp),
// and the shared error format. Objects list every key they carry (additionalProperties false),
// so the contract test catches a key added to a writer but not here. Stateless; thread-safe.
#pragma once

#include <nlohmann/json.hpp>

namespace repose::api {

// Every named schema, keyed by name (what schema::ref(name) points at).
nlohmann::json component_schemas();

// The parts component_schemas() merges, by area.
nlohmann::json job_schemas();        // Job, JobList, Series, Sweep, SweepCreated, Result, ...
nlohmann::json model_schemas();      // Model, ModelVersions, Prediction, SpeedSolution, ...
nlohmann::json diagnosis_schemas();  // Dataset, DatasetList, Diagnosis, Extension, ...
nlohmann::json preset_schemas();     // PresetList (in api/preset_routes.cpp, beside its writer)

}  // namespace repose::api
