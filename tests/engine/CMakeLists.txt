target_sources(engine_unit_tests PRIVATE
  aor_test.cpp block_schedule_test.cpp collision_test.cpp conservation_test.cpp
  contact_batch_test.cpp contact_laws_test.cpp contact_model_test.cpp dem_state_test.cpp
  determinism_test.cpp drum_spec_test.cpp incline_test.cpp mean_error_test.cpp spec_roles_test.cpp
  neighbor_list_test.cpp oblique_impact_test.cpp pair_walk_test.cpp psd_test.cpp
  rotating_wall_test.cpp spatial_sort_test.cpp steady_window_test.cpp)
target_sources(slow_tests PRIVATE drum_test.cpp warm_start_test.cpp)
if(REPOSE_AVX512_KERNEL)
  add_test(NAME EngineBuild.Avx512ObjectExportsOnlyItsLoop
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/avx512_exports_check.sh $<TARGET_FILE:repose_engine>)
  set_tests_properties(EngineBuild.Avx512ObjectExportsOnlyItsLoop PROPERTIES LABELS unit)
endif()
