# The target image on the bus (tools/sil --target cortex-m7: acs-fsw-m7 on QEMU mps2-an500,
# acs-agent, acs-plant). The image is built by each test into one tree of this build
# (incremental after the first); the tests share one DDS domain, the second after the SIL
# tests' (the first is the browser tests'), and so never run at the same time.
math(EXPR agent_domain "${ACS_TEST_DOMAIN_AFTER_SIL} + 1")
if(agent_domain GREATER 232)
  message(FATAL_ERROR "ACS_TEST_DOMAIN_BASE puts the agent tests on domain ${agent_domain}, "
                      "above 232: give a smaller base")
endif()
set(agent_env "ACS_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
              "ACS_AGENT_IMAGE_DIR=${CMAKE_BINARY_DIR}/agent-image")
if(ACS_REQUIRE_ALL)
  list(APPEND agent_env "ACS_REQUIRE_ALL=1")  # a missing cross compiler or QEMU fails
endif()
# acs_add_agent_test(NAME SCRIPT [CASE]): on the agent tests' domain.
function(acs_add_agent_test name script)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${agent_domain} ${ARGN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${agent_env}" TIMEOUT 900
    SKIP_RETURN_CODE 77 RESOURCE_LOCK "dds_domain_${agent_domain}")
endfunction()
acs_add_agent_test(agent_bad_input agent_bad_input.sh)
# The two long equivalence runs (minutes of QEMU) in the plain build only: the sanitizer
# builds run the agent's code through the fault cases below.
if(NOT ACS_SANITIZE)
  acs_add_agent_test(agent_csm agent_csm.sh)
  acs_add_agent_test(agent_ideal agent_ideal.sh)
endif()
foreach(case corrupt kill reset second stop)
  acs_add_agent_test(agent_fault_${case} agent_faults.sh ${case})
endforeach()
