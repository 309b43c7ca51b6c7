# libFuzzer targets, one per parser the service exposes to the network or to files (HTTP request
# through the router, JSON spec, sweep body, results CSV, measurements CSV). Built by the `fuzz`
# preset (clang, REPOSE_FUZZ=ON), whose CMAKE_CXX_FLAGS compile every library with
# -fsanitize=fuzzer-no-link,address,undefined; each target adds libFuzzer's main.
# Seeds: corpus/<target>/ (small valid inputs taken from the tests and the README). Inputs that
# crashed once: crashes/<target>/ (replayed by `fuzz` before fuzzing, so each stays fixed).
# `cmake --build --preset fuzz --target fuzz` runs every target for REPOSE_FUZZ_SECONDS on a
# scratch copy of its seeds; bench/fuzz.sh does the same from a bare checkout.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REPOSE_FUZZ needs clang with libFuzzer: cmake --preset fuzz")
endif()

set(REPOSE_FUZZ_SECONDS 30 CACHE STRING "Seconds the `fuzz` target runs each fuzz target")

set(REPOSE_FUZZ_TARGETS http_request spec_json sweep_body results_csv measurements_csv)
set(fuzz_executables)
foreach(name IN LISTS REPOSE_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND fuzz_executables fuzz_${name})
endforeach()
# The router targets build the service as `repose serve` does (server::build_router).
target_link_libraries(fuzz_http_request PRIVATE repose_server)
target_link_libraries(fuzz_sweep_body PRIVATE repose_server)
target_link_libraries(fuzz_spec_json PRIVATE repose_api)
target_link_libraries(fuzz_results_csv PRIVATE repose_model)
target_link_libraries(fuzz_measurements_csv PRIVATE repose_model)

add_custom_target(fuzz
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh
          --bin-dir ${CMAKE_CURRENT_BINARY_DIR}
          --work-dir ${CMAKE_CURRENT_BINARY_DIR}/run
          --seconds ${REPOSE_FUZZ_SECONDS}
          ${REPOSE_FUZZ_TARGETS}
  DEPENDS ${fuzz_executables}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL
  COMMENT "Fuzzing each target for ${REPOSE_FUZZ_SECONDS} s")
