# Host unit tests of the flight library: SO(3), the law, the references, the component, the
# symbol check and the allocation count (fsw/README.md).
foreach(suite so3 controller reference component)
  acs_add_cpputest(unit_${suite} SOURCES test_${suite}.cpp LIBS acs::fsw)
endforeach()

# Replaces the global operator new/delete, which libCppUTest already defines (leak detector):
# a plain executable that returns non-zero on failure.
add_executable(unit_allocations test_allocations.cpp)
target_link_libraries(unit_allocations PRIVATE acs::fsw acs_warnings)
add_test(NAME unit_allocations COMMAND unit_allocations)

# The symbol check on the library (no heap, exception or RTTI runtime symbols) ...
function(acs_add_symbol_check name library)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:${library}>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
endfunction()
acs_add_symbol_check(fsw_symbols acs_fsw)

# ... and on a canary that calls operator new, which the check must catch: a checker that
# stopped seeing symbols would otherwise pass silently.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/symbols_canary.cpp
     CONTENT "int* symbolsCanary() { return new int(0); }\n")
add_library(symbols_canary STATIC ${CMAKE_CURRENT_BINARY_DIR}/symbols_canary.cpp)
acs_add_symbol_check(fsw_symbols_canary symbols_canary)
set_tests_properties(fsw_symbols_canary PROPERTIES
                     PASS_REGULAR_EXPRESSION "forbidden symbols referenced:.*_Znw")

# The Eigen assertion hook of fsw/include/acs/eigen.hpp traps (no other suite reaches it).
acs_add_cpputest(unit_eigen_assert SOURCES test_eigen_assert.cpp LIBS acs::fsw)
if(ACS_COVERAGE)
  target_compile_definitions(unit_eigen_assert PRIVATE ACS_HAVE_GCOV=1)
endif()
