cmake_minimum_required(VERSION 3.22)
project(acs VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(fsw)

if(NOT CMAKE_CROSSCOMPILING)
  # Warnings for every host target of ours (fsw sets its own, so it stays standalone).
  add_library(acs_warnings INTERFACE)
  target_compile_options(acs_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

  find_package(PkgConfig REQUIRED)
  # CppUTest's CMake package is broken on Debian 12; its pkg-config file works.
  pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

  enable_testing()
  add_subdirectory(sim)
  add_subdirectory(interfaces)
  add_subdirectory(tools)
  add_subdirectory(tests)
endif()

if(CMAKE_CROSSCOMPILING)
  # Target build: the flight library plus its bare-metal test image (PIL on QEMU).
  enable_testing()
  add_subdirectory(tests/target)
endif()
