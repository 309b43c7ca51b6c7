# repose_server: the daemon behind `repose serve` (Beast listener and sessions, job dispatcher
# and local executor, signals).
add_library(repose_server STATIC
  engine_runner.cpp
  executor/dispatcher.cpp
  executor/local_executor.cpp
  executor/run_dir.cpp
  executor/slurm_batch_job.cpp
  executor/slurm_client.cpp
  executor/slurm_executor.cpp
  executor/slurm_outcome.cpp
  executor/subprocess.cpp
  executor/job_result.cpp
  http_server.cpp
  http_session.cpp
  http_session_compute.cpp
  http_session_record.cpp
  http_session_wait.cpp
  http_wire.cpp
  daemon.cpp
  snapshot_keeper.cpp
)
target_include_directories(repose_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_server PUBLIC repose_api repose_service repose_spec repose_storage repose_model repose_engine
  repose_version Boost::boost Threads::Threads)
# The use cases' precompiled header (nlohmann/json, Eigen; the same flags), one fewer to compile.
repose_precompile_reuse(repose_server repose_service)
repose_sanitized_at_O0(repose_server)
# Compiled on its own in unity builds: included into a batch, GCC takes it for a header and warns
# that HttpServer::Impl holds its file-local (anonymous-namespace) types (-Wsubobject-linkage).
set_source_files_properties(http_server.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# The `repose` executable: main plus one file per subcommand in cli/.
add_executable(repose
  main.cpp
  cli/bench_command.cpp
  cli/run_command.cpp
  cli/run_summary_text.cpp
  cli/spec_args.cpp
  cli/vtk_writer.cpp
  cli/diagnose_command.cpp
  cli/calibrate_command.cpp
  cli/design_command.cpp
  cli/fit_command.cpp
  cli/fit_bridge.cpp
  cli/model_fetch.cpp
  cli/model_source.cpp
  cli/model_text.cpp
  cli/predict_command.cpp
  cli/range_check.cpp
  cli/serve_command.cpp
)
target_include_directories(repose PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(repose PRIVATE repose_api repose_model repose_engine repose_version CLI11::CLI11)
target_link_libraries(repose PRIVATE repose_server)
repose_precompile(repose nlohmann/json.hpp CLI/CLI.hpp Eigen/Dense)
