#include "api/openapi_schemas.hpp"

#include "api/error_codes.hpp"
#include "api/json_schema.hpp"
#include "api/spec_schema.hpp"

namespace repose::api {

using namespace schema;

nlohmann::json component_schemas() {
  Json all = {
      {"Error",
       object({{"error", object({{"code", one_of_strings(error_code_names(),
                                                         "machine-readable (the table of "
                                                         "codes: docs/service.md, Errors)")},
                                 {"message", string("what was wrong, in words")},
                                 {"field", nullable(string("the field or parameter at fault"))}},
                                {"field"})}})},
      {"Health", object({{"status", one_of_strings({"ok"})},
                         {"version", string("the server's version")},
                         {"schema_version", integer("the SQLite store's migration level")},
                         {"executor", one_of_strings({"local", "slurm", "none"},
                                                     "where jobs run (GET /v1/executor)")}})},
      {"Executor",
       object({{"kind", one_of_strings({"local", "slurm", "none"})},
               {"config", map_of(string(), "its settings by flag name (serve --slurm-...)")},
               {"submitted", integer("jobs handed to it since the daemon started (slurm: sbatch "
                                     "submissions)")},
               {"running", integer("its unfinished jobs running now")},
               {"pending", integer("its unfinished jobs waiting for resources (Slurm PENDING)")}})},
      {"OpenApiDocument",
       {{"type", "object"},
        {"required", {"openapi", "info", "paths"}},
        {"properties",
         {{"openapi", {{"const", "3.1.0"}}},
          {"info", {{"type", "object"}}},
          {"paths", {{"type", "object"}}}}}}},
      {"Spec", spec_json_schema()},
      {"ResolvedSpec", resolved_spec_json_schema()}};
  for (const Json& part : {job_schemas(), model_schemas(), diagnosis_schemas(), preset_schemas()}) {
    for (const auto& [name, s] : part.items()) all[name] = s;
  }
  return all;
}

}  // namespace repose::api
