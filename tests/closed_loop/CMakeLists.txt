acs_add_cpputest(closed_loop_tests
  SOURCES test_plant.cpp test_metrics.cpp test_study.cpp test_command_script.cpp
  LIBS acs::sim)
# The CSM vehicle's plant side: jets on the rigid body, the IMU (and its benchmark, ignored
# by CTest).
acs_add_cpputest(csm_plant_tests
  SOURCES test_rcs_actuator.cpp test_imu.cpp bench_csm_plant.cpp
  LIBS acs::sim)
# The CSM study in process: the csm component on the CSM plant, both platform alignments.
acs_add_cpputest(csm_study_tests SOURCES test_csm_study.cpp LIBS acs::sim)
# Failed-on jets: the DAP's FDIR on the CSM plant.
acs_add_cpputest(csm_fdir_tests SOURCES test_jet_fdir_loop.cpp LIBS acs::sim)
