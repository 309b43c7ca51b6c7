target_sources(service_unit_tests PRIVATE
  cross_site_test.cpp diagnosis_results_test.cpp diagnosis_routes_test.cpp model_bridge_test.cpp
  model_routes_test.cpp openapi_test.cpp preset_routes_test.cpp result_routes_test.cpp
  router_test.cpp web_assets_test.cpp preset_required_test.cpp predict_batch_test.cpp
  predict_fast_path_test.cpp model_metadata_test.cpp input_ranges_test.cpp
  diagnosis_serving_test.cpp measurement_routes_test.cpp sweep_cancel_test.cpp
  measured_csv_paths_test.cpp predict_scale_up_test.cpp)
target_sources(concurrency_tests PRIVATE
  hostile_input_test.cpp job_routes_test.cpp job_campaign_test.cpp metrics_shards_test.cpp
  predict_cache_test.cpp)
# The coarse study's results (a copy of docs/data/study.csv as of issue 32) for
# diagnosis_results_test.cpp. Defined for the other programs that share its precompiled header
# (tests/CMakeLists.txt, server_test_pch) too: GCC takes a .gch only with the same defines.
foreach(t service_unit_tests concurrency_tests slow_tests server_test_pch)
  target_compile_definitions(${t} PRIVATE REPOSE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()
