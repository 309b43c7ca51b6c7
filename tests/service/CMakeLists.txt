target_sources(concurrency_tests PRIVATE refit_loop_test.cpp)
target_sources(slow_tests PRIVATE trace_test.cpp)
target_sources(service_unit_tests PRIVATE jobs_test.cpp sweeps_test.cpp closed_loop_cases_test.cpp)
target_sources(slow_tests PRIVATE shared_ranges_test.cpp)
