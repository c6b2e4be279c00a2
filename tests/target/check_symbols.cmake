# Heap-, exception- and stdio-free proof by symbol table, for files built for the target,
# against the list of tests/support/forbidden_symbols.cmake (the one the host check uses).
# Run as a script:
#
#   cmake -DNM=<arm-none-eabi-nm> -DMODE=undefined|defined -DFILES=<a;b;...> -P check_symbols.cmake
#
# MODE undefined: the symbols the objects need from outside (`nm -u`): none may be forbidden.
# MODE defined:   every symbol a linked image defines (`nm --defined-only`, code and data but
#                 for the exemptions of the list): none may be forbidden, so none was linked
#                 in from the C library either.
# Fails (non-zero exit) listing every offender with the file that has it, and when no symbol
# at all was read (a check that reads nothing would pass anything).
# With -DEXPECT_FORBIDDEN=<sym;...> it is a self-test instead: it passes only when every
# listed symbol is caught.

cmake_minimum_required(VERSION 3.22)
if(NOT NM OR NOT FILES OR NOT MODE)
  message(FATAL_ERROR "usage: cmake -DNM=... -DMODE=undefined|defined -DFILES=... -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/../support/forbidden_symbols.cmake")

if(MODE STREQUAL "undefined")
  set(nm_args -u)
elseif(MODE STREQUAL "defined")
  set(nm_args --defined-only)
else()
  message(FATAL_ERROR "MODE must be undefined or defined, not '${MODE}'")
endif()

set(offenders "")
set(files 0)
set(checked 0)
foreach(file IN LISTS FILES)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "no such file: ${file}")
  endif()
  execute_process(COMMAND "${NM}" ${nm_args} "${file}"
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${file}: ${err}")
  endif()
  math(EXPR files "${files} + 1")
  get_filename_component(name "${file}" NAME)
  string(REPLACE "\n" ";" lines "${out}")
  set(symbols "")
  foreach(line IN LISTS lines)
    # "         U sym" (undefined) or "00000000 T sym" (defined); A: absolute (linker script)
    if(line MATCHES "^[0-9a-fA-F ]* ([A-Za-z]) ([^ ]+)$")
      set(kind "${CMAKE_MATCH_1}")
      set(sym "${CMAKE_MATCH_2}")
      if(kind STREQUAL "A" OR (MODE STREQUAL "defined" AND NOT kind MATCHES "^[TtWw]$"
                               AND sym IN_LIST ACS_FORBIDDEN_EXEMPT_DATA))
        continue()
      endif()
      list(APPEND symbols "${sym}")
      acs_forbidden_match("${sym}" pattern)
      if(pattern)
        list(APPEND offenders "${name}: ${sym}")
      endif()
    endif()
  endforeach()
  list(LENGTH symbols n)
  math(EXPR checked "${checked} + ${n}")
  if(MODE STREQUAL "undefined")
    list(JOIN symbols " " shown)
    message(STATUS "${name}: ${n} undefined: ${shown}")
  else()
    message(STATUS "${name}: ${n} defined symbols")
  endif()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "no symbol read from ${files} file(s): nm's output not understood")
endif()

if(DEFINED EXPECT_FORBIDDEN)
  # Self-test of this check: every listed symbol must have been caught.
  set(missed "")
  foreach(sym IN LISTS EXPECT_FORBIDDEN)
    if(NOT offenders MATCHES ": ${sym}(;|$)")
      list(APPEND missed "${sym}")
    endif()
  endforeach()
  list(JOIN offenders ", " caught)
  if(missed)
    message(FATAL_ERROR "self-test: the check missed ${missed} (caught: ${caught})")
  endif()
  message(STATUS "self-test OK: caught ${caught}")
  return()
endif()

if(offenders)
  list(JOIN offenders "\n  " text)
  message(FATAL_ERROR "forbidden symbols (${MODE}):\n  ${text}")
endif()
message(STATUS "OK: ${checked} symbols in ${files} file(s), no heap, exception, RTTI, abort, "
               "stdio or system-call symbol")
