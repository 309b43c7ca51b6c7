target_sources(service_unit_tests PRIVATE
  flow_file_test.cpp job_snapshots_test.cpp placed_jobs_test.cpp result_error_test.cpp
  enum_names_test.cpp)
target_sources(concurrency_tests PRIVATE store_test.cpp idempotency_test.cpp)
