# repose_engine: the DEM library. Links only the standard library, Eigen and OpenMP; no I/O.
add_library(repose_engine STATIC
  dem_system.cpp
  drum_spec.cpp
  neighbor_list.cpp
  particles.cpp
)
target_include_directories(repose_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
