# The CTest fuzz smoke run: RUNS executions of FUZZER from the seed corpus SEEDS, new inputs
# written to the scratch folder WORK (emptied first). Fails on any finding or crash.
# Usage: cmake -DFUZZER=... -DSEEDS=... -DWORK=... -DRUNS=... -P smoke.cmake
foreach(var FUZZER SEEDS WORK RUNS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "smoke.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}" "${WORK}-findings")
execute_process(
  COMMAND "${FUZZER}" -runs=${RUNS} -seed=1 -max_len=1024 -print_final_stats=1
          -artifact_prefix=${WORK}-findings/ "${WORK}" "${SEEDS}"
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "fuzz smoke run failed (exit ${result}); reproducer in ${WORK}-findings/")
endif()
