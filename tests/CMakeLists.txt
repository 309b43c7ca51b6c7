# One GoogleTest executable per library; tests are labelled "unit" (fast, also run under the
# sanitizers) or "slow" (real drums and servers, Release only).
function(repose_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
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

add_subdirectory(engine)
add_subdirectory(model)
add_subdirectory(storage)
add_subdirectory(service)
add_subdirectory(api)
add_subdirectory(server)
add_subdirectory(hostile)
add_subdirectory(deploy)
add_subdirectory(openapi)
add_subdirectory(web)
add_subdirectory(slurm)
add_subdirectory(study)
