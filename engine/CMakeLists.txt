# repose_engine: the DEM library. Links only the standard library and OpenMP; no I/O.
#   engine/          particles, walls, neighbour list, the integrator (DemSystem), PSD sampling
#   engine/contact/  the contact model: parameters, laws, geometry per kind, batch loop drivers
#   engine/drum/     the drum scenario: spec, fill, settle, rotate, AoR statistics, benchmark
add_library(repose_engine STATIC
  contact/batch.cpp
  contact/model.cpp
  dem_forces.cpp
  dem_observables.cpp
  dem_rebuild.cpp
  dem_state.cpp
  dem_system.cpp
  drum/bed_metrics.cpp
  drum/bench.cpp
  drum/fill.cpp
  drum/fill_key.cpp
  drum/progress.cpp
  drum/rotate.cpp
  drum/run.cpp
  drum/settle.cpp
  drum/setup.cpp
  drum/spec.cpp
  drum/spec_fields.cpp
  drum/statistics.cpp
  drum/time_step.cpp
  neighbor_list.cpp
  neighbor_springs.cpp
  neighbor_transposed.cpp
  pair_walk.cpp
  particles.cpp
  psd.cpp
  spatial_sort.cpp
)
target_include_directories(repose_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(repose_engine PUBLIC OpenMP::OpenMP_CXX repose_names repose_quantities)
# The contact laws choose values instead of branching so that contact batches vectorise; GCC
# if-converts them only when floating-point operations may not trap (no effect on results).
target_compile_options(repose_engine PRIVATE -fno-trapping-math)
if(REPOSE_AVX512_KERNEL)
  target_sources(repose_engine PRIVATE contact/batch_avx512.cpp pair_walk_avx512.cpp)
  # Their own target flags, so never merged into a unity batch (CMAKE_UNITY_BUILD).
  set_source_files_properties(contact/batch_avx512.cpp pair_walk_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-march=x86-64-v4;-mprefer-vector-width=512"
    SKIP_UNITY_BUILD_INCLUSION ON)
  target_compile_definitions(repose_engine PUBLIC REPOSE_AVX512_KERNEL)
endif()
# Optimised builds compile the engine file by file whatever CMAKE_UNITY_BUILD says, so the inner
# loop's machine code, measured against LIGGGHTS, never depends on which files share a batch.
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  set_target_properties(repose_engine PROPERTIES UNITY_BUILD OFF)
endif()
