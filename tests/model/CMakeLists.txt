target_sources(model_unit_tests PRIVATE
  design_test.cpp extension_test.cpp fit_test.cpp form_test.cpp invert_test.cpp predict_test.cpp
  reference_test.cpp
  diagnosis_measurements_test.cpp diagnosis_sequence_test.cpp diagnosis_stats_test.cpp
  diagnosis_cost_test.cpp diagnosis_test.cpp fill_error_test.cpp bridge_test.cpp
  measurements_csv_test.cpp)
target_sources(slow_tests PRIVATE diagnosis_fdr_test.cpp)
target_sources(model_unit_tests PRIVATE diagnosis_coupling_test.cpp)
