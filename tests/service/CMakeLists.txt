repose_test(closed_loop_trace_tests LABEL slow SOURCES trace_test.cpp LIBS repose_service)
repose_test(refit_loop_tests LABEL unit SOURCES refit_loop_test.cpp LIBS repose_api)
