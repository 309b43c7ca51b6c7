repose_test(server_unit_tests LABEL unit SOURCES dispatcher_test.cpp executor_seam_test.cpp
  placed_dispatch_test.cpp slurm_client_test.cpp snapshot_keeper_test.cpp
  http_server_test.cpp LIBS repose_server)

# Tests that start the real `repose serve` binary and talk HTTP to it.
repose_test(server_process_tests LABEL slow SOURCES serve_test.cpp LIBS SQLite::SQLite3
  nlohmann_json::nlohmann_json)
add_dependencies(server_process_tests repose)
target_compile_definitions(server_process_tests PRIVATE REPOSE_BINARY="$<TARGET_FILE:repose>")
