# The README's curl session, run as printed against a fresh server; its output must keep the
# shape docs/service.md shows. (The README's run command is tests/deploy/run_command_test.sh,
# run by deploy/test.sh: it builds, so it cannot run inside CTest.)
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME readme_curl_session
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/curl_session.py
                 $<TARGET_FILE:repose>)
set_tests_properties(readme_curl_session PROPERTIES LABELS slow TIMEOUT 600)
# Issue 34 at the command line: run needs a preset, the flags' ranges and range messages are the
# API's, and a one-measurement calibration warns.
add_test(NAME cli_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_inputs_test.py
                 $<TARGET_FILE:repose>)
set_tests_properties(cli_inputs PROPERTIES LABELS slow TIMEOUT 120)
# `repose predict --model URL`: the model a running service fitted, the same answer as its
# GET /v1/predict (issue 34 item 9).
add_test(NAME cli_service_model
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_service_model_test.py
                 $<TARGET_FILE:repose> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_service_model PROPERTIES LABELS slow TIMEOUT 120)
# docs/walkthrough.md as printed (measure -> upload -> diagnose -> calibrate -> adopt -> predict
# for the plant) against a fresh server, its answers checked against independent expectations
# (issue 34).
add_test(NAME docs_walkthrough
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough_test.py
                 $<TARGET_FILE:repose>)
set_tests_properties(docs_walkthrough PROPERTIES LABELS slow TIMEOUT 300)
