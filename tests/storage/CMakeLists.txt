repose_test(storage_tests LABEL unit
  SOURCES store_test.cpp flow_file_test.cpp job_snapshots_test.cpp placed_jobs_test.cpp
          result_error_test.cpp
  LIBS repose_storage)
