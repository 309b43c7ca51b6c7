# The OpenAPI contract test (Node.js): the served document checked by an OpenAPI 3.1 validator
# and every route's real answers by JSON Schema 2020-12 (ajv), against a fresh `repose serve`.
# The packages are pinned in package-lock.json and installed by `npm ci` into this build folder
# (a fixture run before the test), never into the source tree. Added only where node and npm are
# installed (deploy/setup.sh installs them).
find_program(REPOSE_NODE node)
find_program(REPOSE_NPM npm)
if(REPOSE_NODE AND REPOSE_NPM)
  foreach(file package.json package-lock.json check.mjs)
    configure_file(${file} ${CMAKE_CURRENT_BINARY_DIR}/${file} COPYONLY)
  endforeach()
  add_test(NAME openapi_npm_ci
           COMMAND ${REPOSE_NPM} ci --no-audit --no-fund --prefer-offline
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(openapi_npm_ci PROPERTIES LABELS slow TIMEOUT 300
                       FIXTURES_SETUP openapi_node_modules)
  add_test(NAME openapi_contract
           COMMAND ${REPOSE_NODE} check.mjs $<TARGET_FILE:repose>
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(openapi_contract PROPERTIES LABELS slow TIMEOUT 900
                       FIXTURES_REQUIRED openapi_node_modules)
else()
  message(STATUS "node or npm not found: the OpenAPI contract test (tests/openapi) is left out")
endif()

# The generated Python client and the plant example (standard library only): the client
# regenerated from the served document must equal examples/repose_client.py, and the example's
# printed numbers must match the paper's eq. 3.
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME openapi_python_client
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/client_check.py
                 $<TARGET_FILE:repose>)
set_tests_properties(openapi_python_client PROPERTIES LABELS slow TIMEOUT 300)
