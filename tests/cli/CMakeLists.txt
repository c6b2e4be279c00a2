add_test(NAME cli_acs_trials
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_acs_trials.sh $<TARGET_FILE:acs-trials>)
add_test(NAME cli_output_safety
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_output_safety.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli_output_safety PROPERTIES SKIP_RETURN_CODE 77)
