# Heap-, exception- and stdio-free proof by symbol table (issue 5, item 2a), for objects
# built for the target. Run as a script:
#
#   cmake -DNM=<arm-none-eabi-nm> -DMODE=undefined|defined -DFILES=<a;b;...> -P check_symbols.cmake
#
# MODE undefined: the symbols the objects need from outside (`nm -u`): none may be forbidden.
# MODE defined:   the functions a linked image defines (`nm --defined-only`, code only):
#                 none may be forbidden (so none was linked in from the C library either).
# Fails (non-zero exit) listing every offender with the object that references it.
# With -DEXPECT_FORBIDDEN=<sym;...> it is a self-test instead: it passes only when every
# listed symbol is caught.

if(NOT NM OR NOT FILES OR NOT MODE)
  message(FATAL_ERROR "usage: cmake -DNM=... -DMODE=undefined|defined -DFILES=... -P ${CMAKE_CURRENT_LIST_FILE}")
endif()

# Mangled or C names (anchored regexes):
set(forbidden
  # heap
  "^(malloc|calloc|realloc|free|memalign|aligned_alloc|posix_memalign|valloc|pvalloc)$"
  "^_(malloc|calloc|realloc|free|memalign)_r$"
  "^_?sbrk(_r)?$"
  # operator new / new[] / delete / delete[] in every overload
  "^_Zn[wa]"
  "^_Zd[la]"
  # C++ ABI runtime: exceptions, guards, atexit, pure virtuals, RTTI support
  "^__cxa_"
  "^__gxx_personality"
  "^_Unwind_"
  "^__aeabi_unwind_cpp_pr"
  "^__aeabi_atexit$"
  "^_ZTI" "^_ZTS" "^_ZTVN10__cxxabiv1"
  # process control and assertions
  "^(abort|exit|_exit|_Exit|atexit|__assert|__assert_func|__assert_fail)$"
  # stdio (newlib reaches stdout/stderr through the reentrancy structure)
  "printf" "scanf"
  "^_?(puts|putchar|putc|fputs|fputc|fwrite|fread|fopen|fclose|fflush|getc|getchar|fgets|perror)(_r)?$"
  "^(stdin|stdout|stderr|_impure_ptr|__getreent|_global_impure_ptr)$"
  # system calls
  "^_?(write|read|open|close|lseek|fstat|isatty|kill|getpid|times|gettimeofday|clock_gettime)(_r)?$"
  "^(time|clock)$"
  # threads
  "^pthread_"
)

if(MODE STREQUAL "undefined")
  set(nm_args -u)
elseif(MODE STREQUAL "defined")
  set(nm_args --defined-only)
else()
  message(FATAL_ERROR "MODE must be undefined or defined, not '${MODE}'")
endif()

set(offenders "")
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
  math(EXPR checked "${checked} + 1")
  get_filename_component(name "${file}" NAME)
  string(REPLACE "\n" ";" lines "${out}")
  set(symbols "")
  foreach(line IN LISTS lines)
    # "         U sym" (undefined) or "00000000 T sym" (defined)
    if(line MATCHES "^[0-9a-fA-F ]* ([A-Za-z]) ([^ ]+)$")
      set(kind "${CMAKE_MATCH_1}")
      set(sym "${CMAKE_MATCH_2}")
      if(MODE STREQUAL "defined" AND NOT kind MATCHES "^[TtWw]$")
        # In an image only functions matter: one that got linked in. (newlib's reentrancy
        # structure _impure_ptr is data, pulled in by libm's errno, not by stdio.)
        continue()
      endif()
      list(APPEND symbols "${sym}")
      foreach(re IN LISTS forbidden)
        if(sym MATCHES "${re}")
          list(APPEND offenders "${name}: ${sym}")
          break()
        endif()
      endforeach()
    endif()
  endforeach()
  list(LENGTH symbols n)
  if(MODE STREQUAL "undefined")
    list(JOIN symbols " " shown)
    message(STATUS "${name}: ${n} undefined: ${shown}")
  else()
    message(STATUS "${name}: ${n} defined functions")
  endif()
endforeach()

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
message(STATUS "OK: ${checked} file(s), no heap, exception, RTTI, abort, stdio or system-call symbols")
