target_sources(service_unit_tests PRIVATE
  cross_site_test.cpp diagnosis_routes_test.cpp hostile_input_test.cpp job_routes_test.cpp
  model_routes_test.cpp openapi_test.cpp result_routes_test.cpp router_test.cpp spec_json_test.cpp
  web_assets_test.cpp)
