# The hostile-request test (issue 12): the real `repose serve` binary against every request the
# issue names and 20,000 generated hostile ones (seeded: the same seed sends the same bytes); the
# daemon must stay up, answer each with a 4xx JSON error (or close the connection on malformed
# HTTP and non-HTTP bytes) and still finish a legitimate job. Python 3 standard library only.
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME hostile_requests
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_requests.py
                 $<TARGET_FILE:repose> --seed 12 --count 20000)
set_tests_properties(hostile_requests PROPERTIES LABELS slow TIMEOUT 300)

# Idle connections at the file-descriptor limit (issue 30, item 9): the server neither spins nor
# stops answering health.
add_test(NAME fd_limit
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fd_limit_test.py
                 $<TARGET_FILE:repose>)
set_tests_properties(fd_limit PROPERTIES LABELS slow TIMEOUT 120)

# SIGTERM while clients open a new connection per request (issue 30, item 7): every request
# sent before the signal is answered. A race: on the code before the fix three runs (about
# 46,000 requests here) found 1-2 resets in each of 3 tries; the fixed code none in 90,000.
add_test(NAME sigterm_new_connections
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/sigterm_new_connections.py
                 $<TARGET_FILE:repose> --runs 3)
set_tests_properties(sigterm_new_connections PROPERTIES LABELS slow TIMEOUT 120)
