target_sources(service_unit_tests PRIVATE
  job_spec_test.cpp http_body_limit_test.cpp http_wire_test.cpp slurm_client_test.cpp
  snapshot_keeper_test.cpp)
target_sources(concurrency_tests PRIVATE
  big_import_test.cpp dispatcher_test.cpp long_poll_test.cpp executor_seam_test.cpp
  http_server_cancel_test.cpp http_server_test.cpp placed_dispatch_test.cpp)
# Tests that start the real `repose serve` binary and talk HTTP to it.
target_sources(slow_tests PRIVATE serve_test.cpp serve_routes_test.cpp)
