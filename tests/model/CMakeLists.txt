repose_test(model_tests LABEL unit
  SOURCES form_test.cpp reference_test.cpp fit_test.cpp predict_test.cpp invert_test.cpp
          extension_test.cpp
          design_test.cpp
  LIBS repose_model)
repose_test(model_csv_tests LABEL unit SOURCES results_csv_test.cpp LIBS repose_api)
repose_test(diagnosis_tests LABEL unit
  SOURCES diagnosis_stats_test.cpp diagnosis_measurements_test.cpp diagnosis_test.cpp
          diagnosis_sequence_test.cpp
  LIBS repose_model)
repose_test(diagnosis_fdr_tests LABEL slow SOURCES diagnosis_fdr_test.cpp LIBS repose_model)
