# SIL over real Fast DDS processes. Each test uses its own domain (two pairs on one domain
# would cross-talk) and kills what it starts.
add_executable(sil_probe sil_probe.cpp)
target_link_libraries(sil_probe PRIVATE acs::bus acs_warnings)

set(SIL_ENV "ACS_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
function(acs_add_sil_test name domain)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${domain}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${SIL_ENV}" TIMEOUT 300)
endfunction()

acs_add_sil_test(sil_equivalence 21)
acs_add_sil_test(sil_failures 22)
acs_add_sil_test(sil_bad_input 23)
acs_add_sil_test(sil_realtime 24)
