add_test(NAME cli_acs_trials
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_acs_trials.sh $<TARGET_FILE:acs-trials>)
add_test(NAME cli_output_safety
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_output_safety.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli_output_safety PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_acs_trials_csm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_acs_trials_csm.sh $<TARGET_FILE:acs-trials>
          $<TARGET_FILE:acs-fsw> $<TARGET_FILE:acs-plant>)
# The README's result tables, cell by cell, against the runs that measure them.
add_test(NAME cli_readme_tables
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_readme_tables.sh $<TARGET_FILE:acs-trials>
          ${PROJECT_SOURCE_DIR}/README.md)
