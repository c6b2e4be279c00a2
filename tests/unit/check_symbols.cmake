# The FSW objects reference no heap, exception or RTTI runtime symbols.
# Lists every undefined symbol of each object (nm -u) and fails on a forbidden one.
# Usage: cmake -DNM=<nm> -DLIBRARY=<static library or object> -P check_symbols.cmake
foreach(var NM LIBRARY)
  if(NOT ${var})
    message(FATAL_ERROR "check_symbols: -D${var}=... is required")
  endif()
endforeach()

# malloc & co., operator new/delete (_Znw*, _Zna*, _Zdl*, _Zda*), the C++ ABI runtime
# (__cxa_*: exceptions, guards, pure virtuals), the unwinder and personality routine, and
# RTTI (typeinfo objects _ZTI*, __dynamic_cast).
set(forbidden
  "^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign)$"
  "^_Z(nw|na|dl|da)"
  "^__cxa_"
  "^__gxx_personality"
  "^_Unwind_"
  "^_ZTI"
  "^__dynamic_cast$")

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
    set(verdict "ok")
    foreach(pattern IN LISTS forbidden)
      if(symbol MATCHES "${pattern}")
        set(verdict "FORBIDDEN")
        list(APPEND offending "${object}: ${symbol}")
      endif()
    endforeach()
    message(STATUS "${verdict}  ${object}: ${symbol}")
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
