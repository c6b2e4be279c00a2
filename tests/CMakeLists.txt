# CppUTest suites, one executable per room, each registered with CTest.
add_library(acs_test_main STATIC test_main.cpp)
target_link_libraries(acs_test_main PUBLIC PkgConfig::CPPUTEST)

# acs_add_cpputest(NAME SOURCES... LIBS ...): a CppUTest executable and its CTest entry.
function(acs_add_cpputest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE acs_test_main acs_warnings ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_subdirectory(unit)
add_subdirectory(closed_loop)
add_subdirectory(cli)
add_subdirectory(study)
add_subdirectory(sil)
add_subdirectory(target/host)
add_subdirectory(ground)
