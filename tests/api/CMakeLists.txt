repose_test(api_service_tests LABEL unit SOURCES router_test.cpp model_routes_test.cpp
  result_routes_test.cpp hostile_input_test.cpp job_routes_test.cpp openapi_test.cpp
  web_assets_test.cpp LIBS repose_api)
repose_test(diagnosis_api_tests LABEL unit SOURCES diagnosis_routes_test.cpp LIBS repose_api)
repose_test(spec_json_tests LABEL unit SOURCES spec_json_test.cpp LIBS repose_api)
