# The flight library's objects reference no forbidden symbol (heap, exceptions, RTTI, abort,
# stdio, system calls, threads: tests/support/forbidden_symbols.cmake, the list the target
# check uses too). Lists every undefined symbol of each object (nm -u) and fails on a
# forbidden one.
# Usage: cmake -DNM=<nm> -DLIBRARY=<static library or object> -P check_symbols.cmake
cmake_minimum_required(VERSION 3.22)
foreach(var NM LIBRARY)
  if(NOT ${var})
    message(FATAL_ERROR "check_symbols: -D${var}=... is required")
  endif()
endforeach()
include("${CMAKE_CURRENT_LIST_DIR}/../support/forbidden_symbols.cmake")

execute_process(COMMAND "${NM}" -u --format=posix "${LIBRARY}"
                OUTPUT_VARIABLE listing ERROR_VARIABLE nm_error RESULT_VARIABLE nm_result)
if(NOT nm_result EQUAL 0)
  message(FATAL_ERROR "check_symbols: ${NM} failed on ${LIBRARY}: ${nm_error}")
endif()

# POSIX format: an archive member starts with "lib.a[member.o]:", then "symbol U" lines
# (w/v for weak undefined).
string(REPLACE "\n" ";" lines "${listing}")
set(object "${LIBRARY}")
set(checked 0)
set(offending "")
foreach(line IN LISTS lines)
  if(line MATCHES "^(.*):$")
    set(object "${CMAKE_MATCH_1}")
  elseif(line MATCHES "^([^ ]+) [Uwv]")
    set(symbol "${CMAKE_MATCH_1}")
    math(EXPR checked "${checked} + 1")
    acs_forbidden_match("${symbol}" pattern)
    if(pattern)
      list(APPEND offending "${object}: ${symbol}")
      message(STATUS "FORBIDDEN  ${object}: ${symbol}")
    else()
      message(STATUS "ok  ${object}: ${symbol}")
    endif()
  endif()
endforeach()

# An empty listing would pass vacuously, e.g. if nm's output format changed: the library
# calls libm at least, so some undefined symbol must have been seen.
if(checked EQUAL 0)
  message(FATAL_ERROR "check_symbols: no undefined symbol parsed from ${LIBRARY}")
endif()
if(offending)
  list(JOIN offending "\n  " offending_text)
  message(FATAL_ERROR "check_symbols: forbidden symbols referenced:\n  ${offending_text}")
endif()
message(STATUS "check_symbols: ${checked} undefined symbols checked, none forbidden")
