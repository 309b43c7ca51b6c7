# repose_api: request->response handlers, spec and CSV parsing (no sockets).
add_library(repose_api STATIC
  csv_table.cpp
  utf8.cpp
  diagnosis_json.cpp
  diagnosis_routes.cpp
  measurements_csv.cpp
  results_csv.cpp
  run_result_json.cpp
  spec_json.cpp
  # HTTP API handlers (service):
  error.cpp
  http_types.cpp
  job_json.cpp
  job_intake.cpp
  job_routes.cpp
  sweep_routes.cpp
  json_response.cpp
  metrics.cpp
  model_params.cpp
  model_routes.cpp
  presets.cpp
  query.cpp
  param_doc.cpp
  result_routes.cpp
  router.cpp
  system_routes.cpp
  # The OpenAPI document and the schemas of its bodies:
  openapi.cpp
  json_schema.cpp
  openapi_schemas.cpp
  job_schemas.cpp
  model_schemas.cpp
  diagnosis_schemas.cpp
)
target_link_libraries(repose_api PUBLIC repose_service repose_engine repose_model repose_storage repose_version nlohmann_json::nlohmann_json)
target_include_directories(repose_api PUBLIC ${PROJECT_SOURCE_DIR})

# The dashboard (web/index.html) compiled into the binary, served at GET /.
file(READ ${PROJECT_SOURCE_DIR}/web/index.html REPOSE_DASHBOARD_HTML)
configure_file(dashboard_html.hpp.in ${PROJECT_BINARY_DIR}/generated/repose/dashboard_html.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/index.html)
