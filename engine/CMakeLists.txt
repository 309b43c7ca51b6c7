# repose_engine: the DEM library. Links only the standard library, Eigen and OpenMP; no I/O.
add_library(repose_engine STATIC
  aor.cpp
  bed_metrics.cpp
  dem_system.cpp
  drum_bench.cpp
  drum_run.cpp
  drum_setup.cpp
  drum_spec.cpp
  fill.cpp
  neighbor_list.cpp
  particles.cpp
  psd.cpp
)
target_include_directories(repose_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
