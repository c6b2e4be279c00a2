# SIL over real Fast DDS processes. Each test uses its own domain (two pairs on one domain
# would cross-talk) and kills what it starts.
add_executable(sil_probe sil_probe.cpp)
target_link_libraries(sil_probe PRIVATE acs::bus acs_test_support acs_warnings)

set(SIL_ENV "ACS_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# The tests take one domain each from BASE on, the browser tests the next one (the end of
# this file checks it). Build trees whose suites may run at the same time on one machine need
# bases that far apart (the presets asan and coverage have their own, 20 apart); a domain id
# is at most 232 with Fast DDS's default port mapping.
set(ACS_TEST_DOMAIN_BASE 21 CACHE STRING "First DDS domain of the SIL tests")
if(NOT ACS_TEST_DOMAIN_BASE MATCHES "^[0-9]+$")
  message(FATAL_ERROR "ACS_TEST_DOMAIN_BASE must be a whole number, not "
                      "'${ACS_TEST_DOMAIN_BASE}'")
endif()
set(acs_next_domain ${ACS_TEST_DOMAIN_BASE})
# acs_add_sil_test(NAME SCRIPT [ARGS...]): the test gets the next domain of the base.
function(acs_add_sil_test name script)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${acs_next_domain} ${ARGN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${SIL_ENV}" TIMEOUT 600
    SKIP_RETURN_CODE 77)
  math(EXPR next "${acs_next_domain} + 1")
  set(acs_next_domain ${next} PARENT_SCOPE)
endfunction()
# acs_add_sil_cases(PREFIX SCRIPT CASE...): one test per case of the script, named
# PREFIX_<case>, all on the next domain and so never run at the same time.
function(acs_add_sil_cases prefix script)
  foreach(case ${ARGN})
    string(REPLACE "-" "_" name "${prefix}_${case}")
    add_test(NAME ${name}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${acs_next_domain} ${case}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${SIL_ENV}" TIMEOUT 600
      SKIP_RETURN_CODE 77 RESOURCE_LOCK "dds_domain_${acs_next_domain}")
  endforeach()
  math(EXPR next "${acs_next_domain} + 1")
  set(acs_next_domain ${next} PARENT_SCOPE)
endfunction()

acs_add_sil_test(sil_equivalence sil_equivalence.sh)
acs_add_sil_test(sil_csm sil_csm.sh)
# The phase-plane jet law over the bus, byte-identical to the direct run.
acs_add_sil_test(sil_csm_phase_plane sil_csm_phase_plane.sh)
acs_add_sil_test(sil_failures sil_failures.sh)
acs_add_sil_test(sil_bad_input sil_bad_input.sh)
acs_add_sil_test(sil_realtime sil_realtime.sh)
# Its deadlines are wall-clock ones: no other test of the run beside it.
set_tests_properties(sil_realtime PROPERTIES RUN_SERIAL TRUE)
acs_add_sil_test(sil_netns sil_netns.sh)
# The skip-or-fail rule of common.sh, on sil_netns.sh without ip and nft. It starts no DDS
# process, so it takes no domain of its own (the argument is only passed on).
add_test(NAME sil_prerequisites
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sil_prerequisites.sh ${ACS_TEST_DOMAIN_BASE})
set_tests_properties(sil_prerequisites PROPERTIES ENVIRONMENT "${SIL_ENV}" TIMEOUT 60)
acs_add_sil_cases(fault sil_faults.sh realtime-restart plant-restart kill-fsw kill-plant)
acs_add_sil_test(sil_outputs sil_outputs.sh)
acs_add_sil_cases(bus sil_one_fsw_one_plant.sh two-fsws two-plants second-plant abandoned
  replaced)
acs_add_sil_cases(run sil_run_config.sh adopts refused paused-plant handover run-end late)
acs_add_sil_test(sil_bus_bench sil_bus_bench.sh)
# The first domain after the SIL tests', for the browser tests (tests/ground).
if(acs_next_domain GREATER 232)
  math(EXPR acs_base_max "232 - (${acs_next_domain} - ${ACS_TEST_DOMAIN_BASE})")
  message(FATAL_ERROR "ACS_TEST_DOMAIN_BASE ${ACS_TEST_DOMAIN_BASE} puts the browser tests on "
                      "domain ${acs_next_domain}, above 232: give a base of 0-${acs_base_max}")
endif()
set(ACS_TEST_DOMAIN_AFTER_SIL ${acs_next_domain} PARENT_SCOPE)
