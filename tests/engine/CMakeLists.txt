repose_test(engine_unit_tests LABEL unit
  SOURCES contact_laws_test.cpp collision_test.cpp conservation_test.cpp oblique_impact_test.cpp
          incline_test.cpp rotating_wall_test.cpp
  LIBS repose_engine)
