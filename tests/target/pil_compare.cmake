# The PIL comparison as one CTest step: run the image on the emulator under
# a timeout, keep its console output, and let the host compare it with its own runs.
#
#   cmake -DEMULATOR=<command;args...> -DIMAGE=<elf> -DHOST_TOOL=<acs-pil-record>
#         -DLOG=<file> -DSUMMARY=<file> -DTIMEOUT=<s> -P pil_compare.cmake
#
# Prints "ACS-PIL-SKIP ..." (the test's SKIP_REGULAR_EXPRESSION) when the host tool is gone;
# fails when the image times out, exits non-zero, or the comparison fails.

foreach(var EMULATOR IMAGE HOST_TOOL LOG SUMMARY TIMEOUT)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "pil_compare.cmake: -D${var}=... is required")
  endif()
endforeach()

if(NOT EXISTS "${HOST_TOOL}")
  message("ACS-PIL-SKIP the host tool ${HOST_TOOL} is missing: build the host preset "
          "(cmake --preset default && cmake --build build) and reconfigure the cortex-m7 build")
  return()
endif()

string(TIMESTAMP t0 "%s")
execute_process(
  COMMAND ${EMULATOR} "${IMAGE}"
  OUTPUT_FILE "${LOG}"
  ERROR_FILE "${LOG}.stderr"
  RESULT_VARIABLE emulator_rc
  TIMEOUT ${TIMEOUT})
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
# QEMU writes the semihosting console to stderr; keep both streams, console first.
file(READ "${LOG}.stderr" console)
file(APPEND "${LOG}" "${console}")
file(REMOVE "${LOG}.stderr")

if(NOT emulator_rc STREQUAL "0")
  message(FATAL_ERROR "the image ${IMAGE} ended with '${emulator_rc}' after about ${seconds} s "
                      "(timeout ${TIMEOUT} s); console output in ${LOG}")
endif()
message("image ran on the emulator in about ${seconds} s; console output in ${LOG}")

execute_process(
  COMMAND "${HOST_TOOL}" compare "${LOG}" --summary "${SUMMARY}"
  RESULT_VARIABLE compare_rc
  TIMEOUT ${TIMEOUT})
if(NOT compare_rc STREQUAL "0")
  message(FATAL_ERROR "the host's comparison failed (${compare_rc}); figures in ${SUMMARY}")
endif()
