# The README's layers, checked on the includes, and the 400-line rule (issue 33): fast, so it
# runs in every build (unit label).
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit TIMEOUT 60)
