# Target-side tests of the flight library, built only when cross-compiling with
# tools/cmake/arm-none-eabi-cortex-m7.cmake (preset cortex-m7):
#
#   acs_fsw_symbols_target   nm -u over every object of acs_fsw: no heap, exceptions, stdio
#                            (the list of tests/support/forbidden_symbols.cmake)
#   acs_fsw_no_dictionary_text  no name, meaning or unit of the dictionary in libacs_fsw.a
#   acs_fsw_no_dictionary_text_canary  that check finds every one in the ground's tables
#   acs_nm_check_canary      the same check must catch every sin of a deliberately bad object
#   acs_nm_check_canary_defined  the defined-symbol check must catch forbidden functions and
#                            RTTI data an object defines
#   acs_nm_check_reads_symbols   a check that reads no symbol fails
#   acs_pil*_symbols         each linked PIL image defines no forbidden symbol either
#   acs_pil                  the PIL image on QEMU mps2-an500: closed loops on the target
#                            (the ideal vehicle and the csm), each step()'s measured stack
#                            within its 1 KiB budget
#   acs_pil_stack_canary     an image whose measured call goes 1536 B deep must fail that
#   acs_pil_table_example    the PIL image replaying the example recorded-input table
#   acs_pil_compare          the PIL comparison with the host: the image replays the inputs
#                            the host recorded (six trials x two error kinds, open loop) and
#                            flies the six manifold trials closed loop, and replays the
#                            IMU samples of the six CSM trials x two error kinds; the host
#                            compares (torques bit-identical or within 1e-12 of the peak,
#                            attitude within 1e-9 rad, jet on-times identical in whole
#                            ticks). Needs the host build's acs-pil-record
#                            (ACS_HOST_BIN, default build/bin); skipped when it is absent.
#
# The PIL images link with -nostartfiles and no system-call stubs (no nosys/rdimon
# specs, no _sbrk, no heap region): any use of the heap or stdio fails the link.

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  message(FATAL_ERROR "tests/target needs the arm-none-eabi GCC toolchain "
                      "(tools/cmake/arm-none-eabi-cortex-m7.cmake)")
endif()

set(ACS_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../..")
get_filename_component(ACS_REPO_ROOT "${ACS_REPO_ROOT}" ABSOLUTE)

# ---- Cost analysis inputs for tools/target-report ------------------------------------
# Per-function stack usage (.su) and the call graph with it (.ci), written next to each
# object of acs_fsw. Neither flag changes the generated code.
target_compile_options(acs_fsw PRIVATE -fstack-usage -fcallgraph-info=su)
# The same for the flight image's own code and its link codec (the report's section 6).
target_compile_options(acs_link PRIVATE -fstack-usage -fcallgraph-info=su)

# sizeof() of the component as the target compiler lays it out (read with nm -S).
add_library(acs_sizeof_probe OBJECT sizeof_probe.cpp)
target_link_libraries(acs_sizeof_probe PRIVATE acs::fsw)

# ---- No ground text in the flight image ---------------------------------------------------
# No string of the dictionary's declaration (names, meanings, units) in libacs_fsw.a; the
# canary, an object holding the ground's tables, must show every one of them.
find_program(ACS_PYTHON3 python3 REQUIRED)
set(ACS_DICTIONARY_DECLARATION ${ACS_REPO_ROOT}/fsw/include/acs/dictionary_table.hpp)
add_test(NAME acs_fsw_no_dictionary_text
  COMMAND ${ACS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_no_dictionary_text.py
          ${ACS_DICTIONARY_DECLARATION} $<TARGET_FILE:acs_fsw>)
add_library(acs_dictionary_text_canary OBJECT dictionary_text_canary.cpp)
target_link_libraries(acs_dictionary_text_canary PRIVATE acs::dictionary_text)
add_test(NAME acs_fsw_no_dictionary_text_canary
  COMMAND ${ACS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_no_dictionary_text.py --canary
          ${ACS_DICTIONARY_DECLARATION} $<TARGET_OBJECTS:acs_dictionary_text_canary>)

# ---- Heap-free proof by symbols --------------------------------------------------------
if(NOT CMAKE_NM)
  message(FATAL_ERROR "arm-none-eabi-nm not found (CMAKE_NM)")
endif()
add_test(NAME acs_fsw_symbols_target
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODE=undefined
          "-DFILES=$<TARGET_OBJECTS:acs_fsw>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)

add_library(acs_nm_canary OBJECT nm_canary.cpp)
add_test(NAME acs_nm_check_canary
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODE=undefined
          "-DFILES=$<TARGET_OBJECTS:acs_nm_canary>"
          "-DEXPECT_FORBIDDEN=malloc$<SEMICOLON>free$<SEMICOLON>_Znaj$<SEMICOLON>_ZdaPv$<SEMICOLON>printf$<SEMICOLON>abort"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
# The defined-symbol check (the mode the PIL images are checked in) on an object defining
# forbidden functions and RTTI data.
add_library(acs_nm_canary_defined OBJECT nm_canary_defined.cpp)
target_compile_options(acs_nm_canary_defined PRIVATE -frtti)  # the toolchain's -fno-rtti undone
add_test(NAME acs_nm_check_canary_defined
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODE=defined
          "-DFILES=$<TARGET_OBJECTS:acs_nm_canary_defined>"
          "-DEXPECT_FORBIDDEN=malloc$<SEMICOLON>free$<SEMICOLON>printf$<SEMICOLON>_Znwj$<SEMICOLON>_ZdlPv$<SEMICOLON>_ZTI10RttiCanary$<SEMICOLON>_ZTS10RttiCanary"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
# A check that reads no symbol (an "nm" that prints nothing: true) must fail, not pass.
find_program(ACS_TRUE_PROGRAM true REQUIRED)
add_test(NAME acs_nm_check_reads_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${ACS_TRUE_PROGRAM} -DMODE=defined
          "-DFILES=$<TARGET_OBJECTS:acs_nm_canary_defined>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
set_tests_properties(acs_nm_check_reads_symbols PROPERTIES
  PASS_REGULAR_EXPRESSION "no symbol read from 1 file")

# ---- PIL image ------------------------------------------------------------------------
# Emulator for every executable made below (CTest prepends it to the test command): the
# image path follows -kernel. QEMU exits with the image's semihosting exit status.
if(NOT DEFINED CMAKE_CROSSCOMPILING_EMULATOR)
  find_program(ACS_QEMU_SYSTEM_ARM qemu-system-arm)
  if(ACS_QEMU_SYSTEM_ARM)
    set(CMAKE_CROSSCOMPILING_EMULATOR
        ${ACS_QEMU_SYSTEM_ARM} -machine mps2-an500 -nographic -monitor none -serial none
        -semihosting-config enable=on,target=native -kernel)
  else()
    message(WARNING "qemu-system-arm not found: the PIL images are built but not run")
  endif()
endif()

# Seconds one QEMU run may take before CTest kills it (a faulting image can spin).
set(ACS_PIL_TIMEOUT 60 CACHE STRING "CTest timeout of each QEMU PIL run [s]")
# A recorded-input table generated by the host (format: tests/target/pil_inputs.hpp).
set(ACS_PIL_INPUTS "" CACHE FILEPATH "Recorded-input table header replayed open loop by acs_pil")

set(ACS_PIL_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld")

add_library(acs_pil_runtime STATIC startup.cpp semihosting.cpp pil_io.cpp stack_meter.cpp)
target_compile_options(acs_pil_runtime PRIVATE -Wall -Wextra -Wpedantic -Werror)

# acs_add_pil_image(NAME [INPUTS header] [STACK_BALLAST bytes] [NO_TEST]): one image, sim's
# plant compiled in, registered as a QEMU test (unless NO_TEST: another test runs it) and a
# symbol check. STACK_BALLAST: a call of that many bytes of stack beside each measured step().
function(acs_add_pil_image name)
  cmake_parse_arguments(ARG "NO_TEST" "INPUTS;STACK_BALLAST" "" ${ARGN})
  add_executable(${name} pil_main.cpp ${ACS_REPO_ROOT}/sim/src/plant.cpp
                         ${ACS_REPO_ROOT}/sim/src/imu.cpp ${ACS_REPO_ROOT}/sim/src/rcs_actuator.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${ACS_REPO_ROOT}/sim/include)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(ARG_INPUTS)
    target_compile_definitions(${name} PRIVATE "ACS_PIL_INPUTS_HEADER=\"${ARG_INPUTS}\"")
  endif()
  if(ARG_STACK_BALLAST)
    target_compile_definitions(${name} PRIVATE "ACS_PIL_STACK_BALLAST=${ARG_STACK_BALLAST}")
  endif()
  # Whole-archive is not needed: the vector table is kept by the linker script (KEEP) and
  # Reset_Handler is the entry point.
  target_link_libraries(${name} PRIVATE acs_pil_runtime acs::fsw)
  target_link_options(${name} PRIVATE
    -nostartfiles
    -T${ACS_PIL_LINKER_SCRIPT}
    -Wl,-Map=$<TARGET_FILE:${name}>.map
    -Wl,--print-memory-usage)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${ACS_PIL_LINKER_SCRIPT})
  if(CMAKE_CROSSCOMPILING_EMULATOR AND NOT ARG_NO_TEST)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
      TIMEOUT ${ACS_PIL_TIMEOUT}
      PASS_REGULAR_EXPRESSION "ACS-PIL PASS"
      FAIL_REGULAR_EXPRESSION "FAULT|ACS-PIL FAIL")
  endif()
  add_test(NAME ${name}_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODE=defined "-DFILES=$<TARGET_FILE:${name}>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
endfunction()

if(ACS_PIL_INPUTS)
  acs_add_pil_image(acs_pil INPUTS "${ACS_PIL_INPUTS}")
else()
  acs_add_pil_image(acs_pil)
endif()
acs_add_pil_image(acs_pil_table_example INPUTS "${CMAKE_CURRENT_SOURCE_DIR}/pil_inputs_example.hpp")

# The stack budget check of the image must refuse a step() deeper than 1 KiB: the canary
# image adds a 1536 B call inside the measured region (within the 4096 B painted).
acs_add_pil_image(acs_pil_stack_canary STACK_BALLAST 1536 NO_TEST)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  add_test(NAME acs_pil_stack_canary COMMAND acs_pil_stack_canary)
  set_tests_properties(acs_pil_stack_canary PROPERTIES
    TIMEOUT ${ACS_PIL_TIMEOUT}
    PASS_REGULAR_EXPRESSION "painted=4096 budget=1024 OVER BUDGET.*ACS-PIL FAIL"
    FAIL_REGULAR_EXPRESSION "FAULT")
endif()

# ---- PIL comparison with the host -------------------------------------------------------
# The host build's acs-pil-record (tests/target/host) records the inputs of the study's runs
# into a table header at build time and compares the image's output with its own runs.
set(ACS_HOST_BIN "${ACS_REPO_ROOT}/build/bin" CACHE PATH
    "Binaries of the host build (acs-pil-record) for the PIL comparison")
set(ACS_PIL_RECORD "${ACS_HOST_BIN}/acs-pil-record")
if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  # Already warned above: nothing to run the image on.
elseif(EXISTS "${ACS_PIL_RECORD}")
  set(ACS_PIL_RECORDED "${CMAKE_CURRENT_BINARY_DIR}/pil_recorded.hpp")
  add_custom_command(OUTPUT "${ACS_PIL_RECORDED}"
    COMMAND "${ACS_PIL_RECORD}" header "${ACS_PIL_RECORDED}"
    DEPENDS "${ACS_PIL_RECORD}"
    COMMENT "Recording the host's PIL inputs (acs-pil-record header)"
    VERBATIM)
  add_custom_target(acs_pil_recorded DEPENDS "${ACS_PIL_RECORDED}")
  acs_add_pil_image(acs_pil_compare INPUTS "${ACS_PIL_RECORDED}" NO_TEST)
  add_dependencies(acs_pil_compare acs_pil_recorded)

  string(REPLACE ";" "$<SEMICOLON>" _acs_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  add_test(NAME acs_pil_compare
    COMMAND ${CMAKE_COMMAND}
            "-DEMULATOR=${_acs_emulator}"
            "-DIMAGE=$<TARGET_FILE:acs_pil_compare>"
            "-DHOST_TOOL=${ACS_PIL_RECORD}"
            "-DLOG=${CMAKE_CURRENT_BINARY_DIR}/acs_pil_compare.log"
            "-DSUMMARY=${CMAKE_CURRENT_BINARY_DIR}/acs_pil_compare.txt"
            "-DTIMEOUT=${ACS_PIL_TIMEOUT}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/pil_compare.cmake)
  unset(_acs_emulator)
  # CTest's own timeout covers both the QEMU run and the host comparison.
  math(EXPR _acs_compare_timeout "${ACS_PIL_TIMEOUT} * 2")
  set_tests_properties(acs_pil_compare PROPERTIES
    TIMEOUT ${_acs_compare_timeout}
    SKIP_REGULAR_EXPRESSION "ACS-PIL-SKIP")
  unset(_acs_compare_timeout)
else()
  add_test(NAME acs_pil_compare
    COMMAND ${CMAKE_COMMAND} -E echo
            "ACS-PIL-SKIP the host tool ${ACS_PIL_RECORD} is missing: build the host preset "
            "(cmake --preset default && cmake --build build) and reconfigure this build "
            "(cmake --preset cortex-m7), or set ACS_HOST_BIN")
  set_tests_properties(acs_pil_compare PROPERTIES SKIP_REGULAR_EXPRESSION "ACS-PIL-SKIP")
endif()

# ---- The flight image over the serial link ------------------------------------------------
# acs-fsw-m7: the component (ideal and csm) in lockstep with the host's acs-agent over UART0
# (fsw/README.md, "The serial link"); run by tools/sil --target cortex-m7 and the agent's
# tests in the host build, which build this preset.
add_executable(acs-fsw-m7 fsw_m7_main.cpp cmsdk_uart.cpp)
# Built for size, as the codec it drives (the component keeps the flight library's flags).
target_compile_options(acs-fsw-m7 PRIVATE -Wall -Wextra -Wpedantic -Werror -Os -fstack-usage
  -fcallgraph-info=su)
target_link_libraries(acs-fsw-m7 PRIVATE acs_pil_runtime acs::link acs::fsw)
target_link_options(acs-fsw-m7 PRIVATE
  -nostartfiles
  -T${ACS_PIL_LINKER_SCRIPT}
  -Wl,-Map=$<TARGET_FILE:acs-fsw-m7>.map
  -Wl,--print-memory-usage)
set_target_properties(acs-fsw-m7 PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${ACS_PIL_LINKER_SCRIPT})
add_test(NAME acs-fsw-m7_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODE=defined "-DFILES=$<TARGET_FILE:acs-fsw-m7>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
