# libFuzzer target of the flight component (preset fuzz: clang-14, ASan + UBSan, -O1 with
# Eigen's assertions on). The root CMakeLists adds -fsanitize=address,undefined and
# fuzzer-no-link to every object; the fuzzer's own main is linked here only.
# The test scaffold's framework-free headers (numbers, rotations, outputs) serve it too.
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_BINARY_DIR}/support)
add_executable(fuzz_component fuzz_component.cpp)
target_link_libraries(fuzz_component PRIVATE acs::fsw acs_test_support)
target_compile_options(fuzz_component PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_options(fuzz_component PRIVATE -fsanitize=fuzzer)

# Smoke run: a fixed number of executions from the committed seeds, with a fixed seed, into
# a scratch corpus that is emptied first (the committed corpus is only read).
set(ACS_FUZZ_SMOKE_RUNS 200000 CACHE STRING "Executions of the CTest fuzz smoke run")
add_test(NAME fuzz_component_smoke
  COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_component>
          -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus
          -DRUNS=${ACS_FUZZ_SMOKE_RUNS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
set_tests_properties(fuzz_component_smoke PROPERTIES TIMEOUT 240)

# libFuzzer target of the console's JSON command decoder, built from its own unit without
# Fast DDS (interfaces/ground/src/command.cpp needs only fsw's headers and nlohmann-json).
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(fuzz_ground_command fuzz_ground_command.cpp
  ${PROJECT_SOURCE_DIR}/interfaces/ground/src/command.cpp)
target_include_directories(fuzz_ground_command PRIVATE
  ${PROJECT_SOURCE_DIR}/interfaces/ground/include)
target_link_libraries(fuzz_ground_command PRIVATE acs::fsw acs::dictionary_text
                                                  nlohmann_json::nlohmann_json)
target_compile_options(fuzz_ground_command PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_options(fuzz_ground_command PRIVATE -fsanitize=fuzzer)
add_test(NAME fuzz_ground_command_smoke
  COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_ground_command>
          -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus_ground
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke-corpus-ground
          -DRUNS=${ACS_FUZZ_SMOKE_RUNS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
set_tests_properties(fuzz_ground_command_smoke PROPERTIES TIMEOUT 240)
