# repose_model: AoR model forms, chi-square fit, prediction with intervals, inversion, sweep
# design. Pure numerics on Eigen (JSON conversion via header-only nlohmann); no I/O.
add_library(repose_model STATIC
  assessment.cpp
  baseline.cpp
  design.cpp
  diagnosis.cpp
  diagnosis_cost.cpp
  diagnosis_fit.cpp
  diagnosis_stats.cpp
  diagnosis_step.cpp
  bridge.cpp
  coupling.cpp
  effects.cpp
  extension.cpp
  fill_error.cpp
  fit.cpp
  fitted_model.cpp
  form.cpp
  invert.cpp
  target_speed.cpp
  measurements.cpp
  measurements_csv.cpp
  model_json.cpp
  observation.cpp
  outliers.cpp
  predict.cpp
  reference_models.cpp
)
target_include_directories(repose_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json repose_names repose_quantities
  repose_text)
repose_precompile(repose_model Eigen/Dense nlohmann/json.hpp)
