# repose_storage: the service's SQLite store (job queue, series, results, model versions, sweeps, measured datasets).
add_library(repose_storage STATIC
  bed_cache.cpp
  binary_file.cpp
  database.cpp
  flow_file.cpp
  flow_store.cpp
  idempotency.cpp
  job_snapshots.cpp
  job_listing.cpp
  job_queue.cpp
  job_restore.cpp
  job_table.cpp
  measurement_datasets.cpp
  model_versions.cpp
  results.cpp
  schema.cpp
  sqlite.cpp
  sweeps.cpp
)
target_include_directories(repose_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_storage PUBLIC repose_engine repose_names SQLite::SQLite3)
repose_sanitized_at_O0(repose_storage)
