add_test(NAME cli_acs_trials
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_acs_trials.sh $<TARGET_FILE:acs-trials>)
