# The shared test scaffold (header-only): numbers, rotations, inputs and the component fixture
# every C++ test uses. Headers are included as "support/<name>.hpp". Only check.hpp and
# component_tester.hpp need CppUTest; the rest also serve the fuzz target and the test tools.
add_library(acs_test_support INTERFACE)
target_include_directories(acs_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acs_test_support INTERFACE acs::fsw)
