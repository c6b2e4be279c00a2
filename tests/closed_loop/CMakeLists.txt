acs_add_cpputest(closed_loop_tests
  SOURCES test_plant.cpp test_metrics.cpp test_study.cpp test_command_script.cpp
  LIBS acs::sim)
