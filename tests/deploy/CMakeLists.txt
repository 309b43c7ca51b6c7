# The README's curl session, run as printed against a fresh server; its output must keep the
# shape docs/service.md shows. (The README's run command is tests/deploy/run_command_test.sh,
# run by deploy/test.sh: it builds, so it cannot run inside CTest.)
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME readme_curl_session
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/curl_session.py
                 $<TARGET_FILE:repose>)
set_tests_properties(readme_curl_session PROPERTIES LABELS slow TIMEOUT 600)
