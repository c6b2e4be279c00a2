# The study tools: the sweep's sampler, dispersions and determinism (threads and MPI ranks),
# the plots and the report.
acs_add_cpputest(study_sampling SOURCES test_sampling.cpp LIBS acs::sim)
acs_add_cpputest(study_dispersions SOURCES test_dispersions.cpp LIBS acs::sim)

add_test(NAME study_acs_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_acs_sweep.sh $<TARGET_FILE:acs-sweep>)
add_test(NAME study_sweep_samples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_samples.sh $<TARGET_FILE:acs-sweep>)
add_test(NAME study_sweep_golden
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_golden.sh $<TARGET_FILE:acs-sweep>)
add_test(NAME study_sweep_command
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_command.sh $<TARGET_FILE:acs-sweep>)
add_test(NAME study_sweep_stream
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_stream.sh $<TARGET_FILE:acs-sweep>)
# Real mpirun, oversubscribed; skipped (77) where OpenMPI is not installed.
foreach(mode same kill differ)
  add_test(NAME study_sweep_mpi_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_mpi.sh ${mode} $<TARGET_FILE:acs-sweep>)
  set_tests_properties(study_sweep_mpi_${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# The csm vehicle's sweep; its mpi mode skipped (77) where OpenMPI is not installed.
foreach(mode samples mpi)
  add_test(NAME study_sweep_csm_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_csm.sh ${mode} $<TARGET_FILE:acs-sweep>
            $<TARGET_FILE:acs-trials>)
  set_tests_properties(study_sweep_csm_${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# The csm sweep's dispersions of the vehicle's jets and centre of mass.
add_test(NAME study_sweep_jets
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_jets.sh $<TARGET_FILE:acs-sweep>)

# The csm sweep's failed jets (the FDIR) and --platform auto.
add_test(NAME study_sweep_fdir
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_fdir.sh $<TARGET_FILE:acs-sweep>)

# One test per folder layout, so that CTest can run them side by side.
foreach(mode trials configs sweep csm-sweep dispersion csm-robustness csm errors)
  add_test(NAME study_plots_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.sh ${mode} ${PROJECT_SOURCE_DIR}/tools
            $<TARGET_FILE_DIR:acs-trials>)
endforeach()

# tools/report's tables on hand-written sweep.csv files.
add_test(NAME study_report_tables
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_report_tables.sh ${PROJECT_SOURCE_DIR}/tools)
