# repose_spec: a simulation spec as documents: parse and print (JSON <-> engine::DrumSpec), its
# hash and branch key (from the engine's field table), the run-result document and the presets a
# request gets. Below the use cases and the executors; no HTTP, no store.
add_library(repose_spec STATIC
  presets.cpp
  run_result.cpp
  spec_hash.cpp
  spec_json.cpp
)
target_include_directories(repose_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_spec PUBLIC repose_engine repose_version nlohmann_json::nlohmann_json)
repose_sanitized_at_O0(repose_spec)
