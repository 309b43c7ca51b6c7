# repose_api: request->response handlers and the schemas of the spec documents (no sockets).
add_library(repose_api STATIC
  cross_site.cpp
  page_cursor.cpp
  diagnosis_advice.cpp
  diagnosis_params.cpp
  diagnosis_routes.cpp
  measurement_routes.cpp
  stored_dataset.cpp
  spec_schema.cpp
  # HTTP API handlers (service):
  error.cpp
  error_codes.cpp
  service_error.cpp
  etag.cpp
  http_types.cpp
  job_json.cpp
  job_intake.cpp
  job_routes.cpp
  sweep_routes.cpp
  sweep_cancel.cpp
  sweep_fields.cpp
  json_response.cpp
  metrics.cpp
  model_params.cpp
  model_routes.cpp
  batch_points.cpp
  predict_batch.cpp
  predict_cache.cpp
  predict_routes.cpp
  prediction_text.cpp
  calibrate_route.cpp
  presets.cpp
  preset_routes.cpp
  query.cpp
  json_body.cpp
  param_doc.cpp
  result_identity.cpp
  result_routes.cpp
  router.cpp
  storage_errors.cpp
  system_routes.cpp
  web_assets.cpp
  ${PROJECT_BINARY_DIR}/generated/repose/web_assets_data.cpp
  # The OpenAPI document and the schemas of its bodies:
  openapi.cpp
  json_schema.cpp
  openapi_schemas.cpp
  job_schemas.cpp
  model_schemas.cpp
  diagnosis_schemas.cpp
)
target_link_libraries(repose_api PUBLIC repose_service repose_spec repose_engine repose_model repose_storage repose_version nlohmann_json::nlohmann_json)
target_include_directories(repose_api PUBLIC ${PROJECT_SOURCE_DIR})
# The use cases' precompiled header (nlohmann/json, Eigen; the same flags), one fewer to compile.
repose_precompile_reuse(repose_api repose_service)
repose_sanitized_at_O0(repose_api)

# The dashboard (web/): its files embedded in the binary as byte arrays at build time, served at
# GET / and GET /assets/{name} (api/web_assets.hpp). web/vendor/ holds the plotting library as
# committed files, so the build never runs node (web/package.json says how they are rebuilt).
set(REPOSE_WEB_FILES
  index.html
  style.css
  api.js
  plots.js
  presets.js
  ranges.js
  eta.js
  jobs_view.js
  job_view.js
  model_view.js
  diagnosis_view.js
  app.js
  vendor/d3.min.js
  vendor/plot.umd.min.js
)
list(TRANSFORM REPOSE_WEB_FILES PREPEND ${PROJECT_SOURCE_DIR}/web/ OUTPUT_VARIABLE REPOSE_WEB_PATHS)
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/generated/repose/web_assets_data.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${PROJECT_BINARY_DIR}/generated/repose/web_assets_data.cpp
          -DROOT=${PROJECT_SOURCE_DIR}/web "-DFILES=${REPOSE_WEB_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_web_assets.cmake
  DEPENDS ${REPOSE_WEB_PATHS} ${PROJECT_SOURCE_DIR}/cmake/embed_web_assets.cmake
  COMMENT "Embedding the dashboard (web/)"
  VERBATIM)
