# SIL over real Fast DDS processes. Each test uses its own domain (two pairs on one domain
# would cross-talk) and kills what it starts.
add_executable(sil_probe sil_probe.cpp)
target_link_libraries(sil_probe PRIVATE acs::bus acs_warnings)

set(SIL_ENV "ACS_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# acs_add_sil_test(NAME SCRIPT DOMAIN [ARGS...])
function(acs_add_sil_test name script domain)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${domain} ${ARGN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${SIL_ENV}" TIMEOUT 600
    SKIP_RETURN_CODE 77)
endfunction()

acs_add_sil_test(sil_equivalence sil_equivalence.sh 21)
acs_add_sil_test(sil_failures sil_failures.sh 22)
acs_add_sil_test(sil_bad_input sil_bad_input.sh 23)
acs_add_sil_test(sil_realtime sil_realtime.sh 24)
acs_add_sil_test(sil_netns sil_netns.sh 25)
acs_add_sil_test(fault_realtime_restart sil_faults.sh 26 realtime-restart)
acs_add_sil_test(fault_plant_restart sil_faults.sh 27 plant-restart)
acs_add_sil_test(fault_kill_fsw sil_faults.sh 28 kill-fsw)
acs_add_sil_test(fault_kill_plant sil_faults.sh 29 kill-plant)
