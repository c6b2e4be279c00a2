# The target image on the bus (tools/sil --target cortex-m7: acs-fsw-m7 on QEMU mps2-an500,
# acs-agent, acs-plant). The fixture agent_image builds the image into one tree of this build
# (incremental after the first) before any test that flies it. The domains after the SIL
# tests' (the first is the browser tests'): one shared by the short tests, which so never run
# at the same time, then one for each long equivalence run, so that those run beside others.
math(EXPR agent_domain "${ACS_TEST_DOMAIN_AFTER_SIL} + 1")
set(agent_env "ACS_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
              "ACS_AGENT_IMAGE_DIR=${CMAKE_BINARY_DIR}/agent-image")
if(ACS_REQUIRE_ALL)
  list(APPEND agent_env "ACS_REQUIRE_ALL=1")  # a missing cross compiler or QEMU fails
endif()
add_test(NAME agent_image COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_image.sh ${agent_domain}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(agent_image PROPERTIES ENVIRONMENT "${agent_env}" TIMEOUT 900
  SKIP_RETURN_CODE 77 FIXTURES_SETUP agent_image)
# acs_add_agent_test(NAME DOMAIN SCRIPT [ARGS...]): flies the image on DOMAIN.
function(acs_add_agent_test name domain script)
  if(domain GREATER 232)
    message(FATAL_ERROR "ACS_TEST_DOMAIN_BASE puts ${name} on domain ${domain}, above 232: "
                        "give a smaller base")
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${domain} ${ARGN}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${agent_env}" TIMEOUT 900
    SKIP_RETURN_CODE 77 RESOURCE_LOCK "dds_domain_${domain}" FIXTURES_REQUIRED agent_image)
endfunction()
acs_add_agent_test(agent_bad_input ${agent_domain} agent_bad_input.sh)
set_tests_properties(agent_bad_input PROPERTIES FIXTURES_REQUIRED "")  # no image: no QEMU
# tools/study --target's pass-through to tools/sil, on stand-ins: no bus, no domain.
add_test(NAME agent_study_target COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_study.sh ${agent_domain}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(agent_study_target PROPERTIES ENVIRONMENT "${agent_env}" TIMEOUT 60)
acs_add_agent_test(agent_console ${agent_domain} agent_console.sh)
foreach(case corrupt kill reset boot second stop)
  acs_add_agent_test(agent_fault_${case} ${agent_domain} agent_faults.sh ${case})
endforeach()
# The long equivalence runs (minutes of QEMU) in the plain build only: the sanitizer builds run
# the agent's code through the fault cases above. The CSM's six trials per alignment and law.
if(NOT ACS_SANITIZE)
  set(domain ${agent_domain})
  foreach(alignment N realigned)
    foreach(law euler manifold)
      math(EXPR domain "${domain} + 1")
      acs_add_agent_test(agent_csm_${alignment}_${law} ${domain} agent_csm.sh ${alignment} ${law})
      list(APPEND long_tests agent_csm_${alignment}_${law})
    endforeach()
  endforeach()
  math(EXPR domain "${domain} + 1")
  acs_add_agent_test(agent_ideal ${domain} agent_ideal.sh)
  # About 80 s each on an idle machine, 28 minutes on one loaded twenty times over: a bound only.
  # Their COST starts them early (after the browser chain's), not as the run's tail.
  set_tests_properties(${long_tests} agent_ideal PROPERTIES TIMEOUT 3600 COST 500)
endif()
