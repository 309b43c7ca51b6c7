# repose_service: the use cases between the HTTP API and the libraries: the models that answer
# predictions, publishing a model version, the refit loop, the closed loop's engine-backed
# tracing, and running one job (run_job.hpp: the same in the daemon and in `repose run`). No
# HTTP here; the API and the CLI call it, never the reverse.
add_library(repose_service STATIC
  log.cpp
  model_registry.cpp
  refit/publish.cpp
  refit/refit_loop.cpp
  run_job.cpp
  thread_priority.cpp
  closed_loop/trace.cpp
)
target_include_directories(repose_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_service PUBLIC repose_spec repose_engine repose_model repose_storage
  nlohmann_json::nlohmann_json Threads::Threads)
repose_precompile(repose_service nlohmann/json.hpp)
repose_sanitized_at_O0(repose_service)
