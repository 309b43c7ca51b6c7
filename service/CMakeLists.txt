# repose_service: the application layer, the use cases between the adapters (the HTTP API, the
# CLI) and the libraries: the jobs and sweeps (jobs.hpp, sweeps.hpp), the models that answer
# predictions, publishing a model version, the refit loop, the closed loop's engine-backed
# tracing, and running one job (run_job.hpp: the same in the daemon and in `repose run`). No HTTP
# here; the API and the CLI call it, never the reverse.
add_library(repose_service STATIC
  log.cpp
  calibrate.cpp
  datasets.cpp
  diagnose.cpp
  jobs.cpp
  job_intake.cpp
  job_events.cpp
  model_registry.cpp
  predict.cpp
  scale_up.cpp
  results.cpp
  results_dataset.cpp
  sweep_order.cpp
  sweeps.cpp
  refit/publish.cpp
  refit/refit_loop.cpp
  run_job.cpp
  thread_priority.cpp
  closed_loop/diagnosis_json.cpp
  extend.cpp
  closed_loop/trace.cpp
)
target_include_directories(repose_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_service PUBLIC repose_spec repose_engine repose_model repose_storage
  nlohmann_json::nlohmann_json Threads::Threads)
repose_precompile(repose_service nlohmann/json.hpp Eigen/Dense)
repose_sanitized_at_O0(repose_service)
