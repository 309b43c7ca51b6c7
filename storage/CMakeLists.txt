# repose_storage: the service's SQLite store (jobs, series, results, model versions, measurements).
add_library(repose_storage STATIC
  bed_cache.cpp
  sqlite.cpp
  schema.cpp
  measurement_store.cpp
  records.cpp
  store.cpp
)
target_include_directories(repose_storage PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_storage PUBLIC repose_engine SQLite::SQLite3)
