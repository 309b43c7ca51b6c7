# Four GoogleTest executables, so that a build compiles four test precompiled headers and links four
# test programs (there were fourteen, one per folder and label; their headers alone were 9 % of a
# release build's CPU).
# Each folder below adds its test files to them. Tests are labelled "unit" (fast, also run under
# the sanitizers) or "slow" (real drums and servers, Release only).
function(repose_test name)
  cmake_parse_arguments(T "" "LABEL" "LIBS" ${ARGN})
  add_executable(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  repose_precompile(${name} gtest/gtest.h nlohmann/json.hpp)
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
  if(T_LABEL STREQUAL "unit")
    add_dependencies(unit_tests ${name})
  endif()
endfunction()

# `unit_tests` builds only the fast tests (what the sanitizer run needs).
add_custom_target(unit_tests)

repose_test(engine_unit_tests LABEL unit LIBS repose_engine)
repose_test(model_unit_tests LABEL unit LIBS repose_model)
# The store, the refit, the HTTP mapping and the server: what the ThreadSanitizer build runs.
repose_test(service_unit_tests LABEL unit LIBS repose_server)
repose_sanitized_at_O0(service_unit_tests)
# Real drums, the false-discovery study and the real `repose serve` binary over HTTP.
repose_test(slow_tests LABEL slow LIBS repose_service SQLite::SQLite3 nlohmann_json::nlohmann_json)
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
