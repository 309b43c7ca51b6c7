# Five GoogleTest executables, so that a build compiles few test precompiled headers and links few
# test programs (there were fourteen, one per folder and label; their headers alone were 9 % of a
# release build's CPU).
# Each folder below adds its test files to them. Tests are labelled "unit" or "concurrency" (fast,
# also run under AddressSanitizer + UBSan; the concurrency ones under ThreadSanitizer too) or
# "slow" (real drums and servers, Release only).
# Under the sanitizers a test program runs as REPOSE_TEST_SHARDS processes, each a GoogleTest shard
# of its tests (GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX), not as one process per test: an
# instrumented program takes about 0.1 s to start, a third of the ASan stage's CPU (docs/build.md).
# Every test still runs; each shard writes its report to gtest-reports/, where deploy/test.sh
# counts them. Release builds keep one CTest test per GoogleTest test.
set(REPOSE_TEST_SHARDS 4 CACHE STRING "Processes per test program in the sanitizer builds")
function(repose_test_shards name label)
  math(EXPR last "${REPOSE_TEST_SHARDS} - 1")
  foreach(k RANGE ${last})
    add_test(NAME ${name}.shard${k}
             COMMAND ${name} --gtest_brief=1
                     --gtest_output=json:${CMAKE_BINARY_DIR}/gtest-reports/${name}.shard${k}.json)
    set_tests_properties(${name}.shard${k} PROPERTIES LABELS ${label} TIMEOUT 900 ENVIRONMENT
                         "GTEST_TOTAL_SHARDS=${REPOSE_TEST_SHARDS};GTEST_SHARD_INDEX=${k}")
  endforeach()
endfunction()

# repose_test(NAME LABEL label LIBS lib... [PCH header...] [PCH_FROM target]): PCH adds headers to
# the precompiled GoogleTest and nlohmann/json; PCH_FROM reuses another test program's precompiled
# header (same flags) instead of compiling one more.
function(repose_test name)
  cmake_parse_arguments(T "" "LABEL;PCH_FROM" "LIBS;PCH" ${ARGN})
  add_executable(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(T_PCH_FROM)
    repose_precompile_reuse(${name} ${T_PCH_FROM})
  else()
    repose_precompile(${name} gtest/gtest.h nlohmann/json.hpp ${T_PCH})
  endif()
  if(REPOSE_SANITIZE OR REPOSE_TSAN)
    repose_test_shards(${name} ${T_LABEL})
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
  endif()
  if(T_LABEL MATCHES "^(unit|concurrency)$")
    add_dependencies(unit_tests ${name})
  endif()
endfunction()

# repose_harness_at_O1(TARGET): in optimised builds, compile TARGET's own files (set-up and checks
# of the store, the HTTP mapping, the server and the real binary; the code under test is the
# libraries', at -O3) at -O1, which costs 0.6x the compile time of -O3 (docs/build.md). Not for the
# engine and model tests, which instantiate the header-inline numerics they check.
function(repose_harness_at_O1 target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
endfunction()

# `unit_tests` builds only the fast tests (what the AddressSanitizer run needs).
add_custom_target(unit_tests)

repose_test(engine_unit_tests LABEL unit LIBS repose_engine)
repose_test(model_unit_tests LABEL unit LIBS repose_model PCH Eigen/Dense)
# The precompiled header (GoogleTest, nlohmann/json, Eigen) of the three test programs below that
# link the server, held by a target of its own: REUSE_FROM makes a program wait for the whole
# target it reuses from, and a program held the header before, so the next one's compiles waited
# for that program's compiles and link (40 s of one idle core at the end of the ASan build).
# It has their flags (the same libraries, the harness's optimisation level, the test data define),
# which GCC checks before it takes a .gch.
add_library(server_test_pch OBJECT server_test_pch.cpp)
target_include_directories(server_test_pch PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(server_test_pch PRIVATE repose_server GTest::gtest)
repose_precompile(server_test_pch gtest/gtest.h nlohmann/json.hpp Eigen/Dense)
repose_sanitized_at_O0(server_test_pch)
repose_harness_at_O1(server_test_pch)
# The concurrent tests (queues, workers, the HTTP server's threads, the store under writers): what
# the ThreadSanitizer build compiles and runs, so that it compiles 15 test files, not 51.
repose_test(concurrency_tests LABEL concurrency LIBS repose_server PCH_FROM server_test_pch)
repose_sanitized_at_O0(concurrency_tests)
repose_harness_at_O1(concurrency_tests)
# The rest of the store, the refit, the HTTP mapping and the server.
repose_test(service_unit_tests LABEL unit LIBS repose_server PCH_FROM server_test_pch)
repose_sanitized_at_O0(service_unit_tests)
repose_harness_at_O1(service_unit_tests)
# Real drums, the false-discovery study and the real `repose serve` binary over HTTP (built only
# in release, at the harness's -O1 as the two above).
repose_test(slow_tests LABEL slow LIBS repose_server SQLite::SQLite3 nlohmann_json::nlohmann_json
            PCH_FROM server_test_pch)
repose_harness_at_O1(slow_tests)
add_dependencies(slow_tests repose)

add_subdirectory(engine)
add_subdirectory(model)
add_subdirectory(storage)
add_subdirectory(service)
add_subdirectory(spec)
add_subdirectory(api)
add_subdirectory(server)
add_subdirectory(hostile)
add_subdirectory(deploy)
add_subdirectory(openapi)
add_subdirectory(web)
add_subdirectory(slurm)
add_subdirectory(study)
add_subdirectory(layout)
