# The one list of symbols the flight library may neither reference nor bring into an image
# (fsw/README.md, "Flight rules"): no heap, no exceptions, no RTTI, no process control or
# assertions that abort, no stdio, no system calls, no threads. Included by the host check
# (tests/unit/check_symbols.cmake, nm -u of libacs_fsw.a) and the target one
# (tests/target/check_symbols.cmake, nm -u of each object and nm --defined-only of each PIL
# image), so that both judge by the same list.
#
# ACS_FORBIDDEN_SYMBOLS: anchored regular expressions over mangled (or C) names.
set(ACS_FORBIDDEN_SYMBOLS
  # heap
  "^(malloc|calloc|realloc|reallocarray|free|memalign|aligned_alloc|posix_memalign|valloc|pvalloc)$"
  "^_(malloc|calloc|realloc|free|memalign)_r$"
  "^_?sbrk(_r)?$"
  # operator new / new[] / delete / delete[] in every overload
  "^_Zn[wa]"
  "^_Zd[la]"
  # C++ ABI runtime: exceptions, guards, atexit, pure virtuals; the unwinder
  "^__cxa_"
  "^__gxx_personality"
  "^_Unwind_"
  "^__aeabi_unwind_cpp_pr"
  "^__aeabi_atexit$"
  # RTTI: typeinfo objects and names, the typeinfo vtables, dynamic_cast
  "^_ZTI" "^_ZTS" "^_ZTVN10__cxxabiv1"
  "^__dynamic_cast$"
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

# Defined in an image without breaking a rule: newlib's libm sets errno through its
# reentrancy structure, so the pointer to it is linked in as data, stdio or not.
set(ACS_FORBIDDEN_EXEMPT_DATA "_impure_ptr")

# acs_forbidden_match(SYMBOL OUT): OUT is the first pattern SYMBOL matches, or empty.
function(acs_forbidden_match symbol out)
  foreach(re IN LISTS ACS_FORBIDDEN_SYMBOLS)
    if(symbol MATCHES "${re}")
      set(${out} "${re}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()
