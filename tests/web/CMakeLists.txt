# The dashboard's browser test (label `browser`): Debian's chromium driven by playwright-core
# (pinned in package-lock.json, `npm ci` into this build folder by a fixture), against a fresh
# `repose serve`. Screenshots of every view land in <build>/web-test/. deploy/setup.sh installs
# node, npm and chromium, so ./deploy/test.sh always runs it; without chromium the test reports
# itself skipped (exit 77).
find_program(REPOSE_NODE node)
find_program(REPOSE_NPM npm)
if(REPOSE_NODE AND REPOSE_NPM)
  foreach(file package.json package-lock.json dashboard_test.mjs)
    configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
  endforeach()
  add_test(NAME web_npm_ci
           COMMAND ${REPOSE_NPM} ci --no-audit --no-fund --prefer-offline
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(web_npm_ci PROPERTIES LABELS browser TIMEOUT 300
                       FIXTURES_SETUP web_node_modules)
  add_test(NAME web_dashboard
           COMMAND ${REPOSE_NODE} dashboard_test.mjs $<TARGET_FILE:repose> ${PROJECT_BINARY_DIR}/web-test
                   ${PROJECT_SOURCE_DIR}/docs/data/study.csv
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(web_dashboard PROPERTIES LABELS browser TIMEOUT 420 SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED web_node_modules)
else()
  message(STATUS "node or npm not found: the dashboard's browser test (tests/web) is left out")
endif()
