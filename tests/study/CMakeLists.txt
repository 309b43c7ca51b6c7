# The committed studies (docs/data/study-quick.csv, study.csv) refit to the coefficients
# docs/study.md reports for each, and the bridge's learning curve recomputed from them and
# study-coarse-interior.csv, and the `paper` runs of docs/data/table4-paper.csv against Table 4.
find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
add_test(NAME study_csv_refit
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_fit_test.py
                 $<TARGET_FILE:repose> ${PROJECT_SOURCE_DIR})
set_tests_properties(study_csv_refit PROPERTIES LABELS slow TIMEOUT 120)

# A tiny study stopped halfway, carried to a fresh database by its results CSV and resumed there
# with bench/drum_study.py, equals the same study run without a stop (issue 31, item 1).
add_test(NAME study_resume
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_resume_test.py
                 $<TARGET_FILE:repose> ${PROJECT_SOURCE_DIR})
set_tests_properties(study_resume PROPERTIES LABELS slow TIMEOUT 600)
