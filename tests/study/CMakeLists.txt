# The committed study (docs/data/study.csv) refits to the coefficients docs/study.md reports.
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME study_csv_refit
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_fit_test.py
                 $<TARGET_FILE:repose> ${PROJECT_SOURCE_DIR})
set_tests_properties(study_csv_refit PROPERTIES LABELS slow TIMEOUT 120)
