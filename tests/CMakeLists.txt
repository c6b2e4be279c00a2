# CppUTest suites, one executable per room, each registered with CTest; every one gets the
# shared scaffold of tests/support.
add_subdirectory(support)
add_library(acs_test_main STATIC test_main.cpp)
target_link_libraries(acs_test_main PUBLIC PkgConfig::CPPUTEST acs_test_support)

# acs_add_cpputest(NAME SOURCES... LIBS ...): a CppUTest executable and its CTest entry,
# labelled "fast": in process, seconds in all (ctest --preset fast runs only these).
function(acs_add_cpputest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE acs_test_main acs_warnings ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS fast)
endfunction()

add_subdirectory(unit)
add_subdirectory(closed_loop)
add_subdirectory(cli)
if(TARGET acs-sweep)
  add_subdirectory(study)
endif()
add_subdirectory(sil)
add_subdirectory(agent)
add_subdirectory(bus)
add_subdirectory(target/host)
add_subdirectory(target/report)
add_subdirectory(consumer/recipe)
# The PIL recorder builds its study configuration from the scaffold too.
target_link_libraries(acs-pil-record PRIVATE acs_test_support)
if(TARGET acs-ground)
  add_subdirectory(ground)
endif()
