# Host unit tests of the flight library: SO(3), the law, the references, the component, the
# CSM's DAP parts and vehicle, the symbol check and the allocation count (fsw/README.md).
foreach(suite so3 controller reference component component_commands gimbal gimbal_error
              imu_attitude jet_selection rate_observer csm_gains csm_vehicle jet_fdir
              platform_planner phase_plane)
  acs_add_cpputest(unit_${suite} SOURCES test_${suite}.cpp LIBS acs::fsw)
endforeach()

# The serial link's frame codec (fsw/link): COBS, CRC-32, sequence checks, the payloads.
acs_add_cpputest(unit_link SOURCES test_link.cpp LIBS acs::link)

# Operations: command dispatch, the event log; the dictionary against the code, and
# acs-dictionary's export of it, run and parsed.
acs_add_cpputest(unit_commands SOURCES test_commands.cpp LIBS acs::fsw)
acs_add_cpputest(unit_events SOURCES test_events.cpp LIBS acs::fsw)
find_package(nlohmann_json 3 REQUIRED)
acs_add_cpputest(unit_dictionary SOURCES test_dictionary.cpp
                 LIBS acs::dictionary_text nlohmann_json::nlohmann_json)
target_compile_definitions(unit_dictionary PRIVATE
                           ACS_DICTIONARY_TOOL="$<TARGET_FILE:acs-dictionary>")
add_dependencies(unit_dictionary acs-dictionary)

# The mode transition table of fsw/README.md, read from the README and run on the component.
acs_add_cpputest(unit_modes SOURCES test_modes.cpp LIBS acs::dictionary_text)
target_compile_definitions(unit_modes PRIVATE ACS_FSW_README="${PROJECT_SOURCE_DIR}/fsw/README.md")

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

# ... and on the target check's canary (tests/target/nm_canary.cpp: new[] with its length check,
# delete[], malloc, free, printf, abort), built for the host, which the check must catch in full: a checker
# that stopped seeing symbols, or a list that lost an entry, would otherwise pass silently.
# nm lists the symbols sorted by name, so they are caught in this order.
add_library(symbols_canary STATIC ${PROJECT_SOURCE_DIR}/tests/target/nm_canary.cpp)
acs_add_symbol_check(fsw_symbols_canary symbols_canary)
set_tests_properties(fsw_symbols_canary PROPERTIES PASS_REGULAR_EXPRESSION
  "forbidden symbols referenced:.*: _ZdaPv.*: _Znam.*: __cxa_throw_bad_array_new_length.*: abort.*: free.*: malloc.*: printf")

# No name, meaning or unit of the dictionary in the flight library's archive (the target build
# checks its own), and the check's canary: an object holding the ground's tables must fail it.
find_program(ACS_PYTHON3 python3 REQUIRED)
set(ACS_DICTIONARY_DECLARATION ${PROJECT_SOURCE_DIR}/fsw/include/acs/dictionary_table.hpp)
set(ACS_NO_DICTIONARY_TEXT ${PROJECT_SOURCE_DIR}/tests/target/check_no_dictionary_text.py)
# Not under the sanitizers: their metadata spells the code's own identifiers (a field "roll",
# a file "commands.cpp"), words the dictionary shares.
if(NOT ACS_SANITIZE)
  add_test(NAME fsw_no_dictionary_text
           COMMAND ${ACS_PYTHON3} ${ACS_NO_DICTIONARY_TEXT} ${ACS_DICTIONARY_DECLARATION}
                   $<TARGET_FILE:acs_fsw>)
  set_tests_properties(fsw_no_dictionary_text PROPERTIES LABELS fast)
  # Its canary likewise: an optimized sanitizer build merges and drops the canary's short strings.
  add_library(dictionary_text_canary OBJECT
              ${PROJECT_SOURCE_DIR}/tests/target/dictionary_text_canary.cpp)
  target_link_libraries(dictionary_text_canary PRIVATE acs::dictionary_text acs_warnings)
  add_test(NAME fsw_no_dictionary_text_canary
           COMMAND ${ACS_PYTHON3} ${ACS_NO_DICTIONARY_TEXT} --canary ${ACS_DICTIONARY_DECLARATION}
                   $<TARGET_OBJECTS:dictionary_text_canary>)
  set_tests_properties(fsw_no_dictionary_text_canary PROPERTIES LABELS fast)
endif()

# The Eigen assertion hook of fsw/include/acs/eigen.hpp traps (no other suite reaches it).
acs_add_cpputest(unit_eigen_assert SOURCES test_eigen_assert.cpp LIBS acs::fsw)
if(ACS_COVERAGE)
  target_compile_definitions(unit_eigen_assert PRIVATE ACS_HAVE_GCOV=1)
endif()

# The allocation count and the symbol checks are fast host tests too.
set_tests_properties(unit_allocations fsw_symbols fsw_symbols_canary PROPERTIES LABELS fast)

# The docs' generated tables (tools/doc-tables) as the declaration prints them, and the check
# failing on a copy with one cell edited.
add_test(NAME doc_tables
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_tables.sh ${PROJECT_SOURCE_DIR}/tools/doc-tables
                 $<TARGET_FILE:acs-dictionary> ${PROJECT_SOURCE_DIR}/interfaces/ICD.md
                 ${PROJECT_SOURCE_DIR}/fsw/README.md)
set_tests_properties(doc_tables PROPERTIES LABELS fast)
