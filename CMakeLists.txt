cmake_minimum_required(VERSION 3.22)
project(acs VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ---- Instrumented host builds (presets asan, coverage, fuzz) ----------------------------
# Each applies to every target of the tree, compile and link, fsw included; set before any
# add_subdirectory so that every directory inherits it.
option(ACS_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer, abort on the first report" OFF)
option(ACS_COVERAGE "gcov instrumentation (--coverage) for gcovr" OFF)
option(ACS_FUZZ "Only the flight library and its libFuzzer target (needs clang)" OFF)
if(ACS_SANITIZE OR ACS_FUZZ)
  set(ACS_SANITIZERS address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Out-of-range float-to-integer conversions are undefined too; clang's "undefined" has it.
    string(APPEND ACS_SANITIZERS ",float-cast-overflow")
  endif()
  add_compile_options(-fsanitize=${ACS_SANITIZERS} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ACS_SANITIZERS})
endif()
if(ACS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ACS_FUZZ needs clang (libFuzzer): use the preset fuzz")
  endif()
  # Coverage feedback for the fuzzer on every object; the fuzzer's main only on its target.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ACS_COVERAGE)
  # Atomic counters: acs-sweep runs trials on several threads, and racing plain increments
  # lose counts until gcov derives negative branch counts (gcovr then refuses the file).
  add_compile_options(--coverage -fprofile-update=atomic)
  add_link_options(--coverage)
endif()

add_subdirectory(fsw)
add_subdirectory(fsw/link)

if(ACS_FUZZ)
  # The fuzz build is the flight library and its fuzzer only (tests/fuzz), with a smoke test.
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(NOT CMAKE_CROSSCOMPILING)
  # Warnings for every host target of ours (fsw sets its own, so it stays standalone).
  add_library(acs_warnings INTERFACE)
  target_compile_options(acs_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
  if(ACS_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Under -fsanitize=address at -O1, GCC 12's -Wmaybe-uninitialized flags libstdc++'s own
    # <regex> (a false positive of its flow analysis); the default build keeps it an error.
    target_compile_options(acs_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()

  find_package(PkgConfig REQUIRED)
  # CppUTest's CMake package is broken on Debian 12; its pkg-config file works.
  pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

  # Optional parts, each built when its prerequisite is on the machine: the console (acs-ground,
  # its page, the browser tests) needs npm, the sweep (acs-sweep, the study tests) MPI. Each
  # tool installs its own (tools/lib/common.sh); ACS_REQUIRE_ALL=ON, as tools/test sets it,
  # makes a missing one a configure error, so that no test leaves the suite unseen.
  option(ACS_REQUIRE_ALL "Fail the configure when an optional part's prerequisite is missing" OFF)
  # acs_optional_part(FOUND PART PREREQUISITE): reports PART left out when FOUND is false.
  function(acs_optional_part found part prerequisite)
    if(NOT ${found})
      if(ACS_REQUIRE_ALL)
        message(FATAL_ERROR "${part} needs ${prerequisite}, which is missing (ACS_REQUIRE_ALL)")
      endif()
      message(STATUS "acs: ${part} left out: ${prerequisite} not found")
    endif()
  endfunction()

  enable_testing()
  add_subdirectory(sim)
  add_subdirectory(interfaces)
  if(ACS_SANITIZE)
    # Fast DDS itself trips one ASan check at exit: see the file for the report and why.
    target_sources(acs_bus INTERFACE
      ${CMAKE_CURRENT_SOURCE_DIR}/tools/sanitizers/fastdds_asan_defaults.cpp)
  endif()
  add_subdirectory(tools)
  add_subdirectory(tests)
endif()

if(CMAKE_CROSSCOMPILING)
  # Target build: the flight library plus its bare-metal test image (PIL on QEMU).
  enable_testing()
  add_subdirectory(tests/target)
endif()
