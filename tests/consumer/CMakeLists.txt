# A user's build of the flight library, stand-alone: it consumes acs_fsw
# either as an installed CMake package or as a source subdirectory, for the host or, with
# -DCMAKE_TOOLCHAIN_FILE=tools/cmake/arm-none-eabi-cortex-m7.cmake, for the target.
#
#   package:       cmake -S tests/consumer -B b -DCMAKE_PREFIX_PATH=<install prefix>
#   subdirectory:  cmake -S tests/consumer -B b -DACS_CONSUMER_FSW_SOURCE_DIR=<repo>/fsw
#
# tools/consumer-check builds it all four ways.
cmake_minimum_required(VERSION 3.22)
project(acs_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(ACS_CONSUMER_FSW_SOURCE_DIR "" CACHE PATH
    "Build acs_fsw from this source directory (add_subdirectory) instead of find_package")

if(ACS_CONSUMER_FSW_SOURCE_DIR)
  add_subdirectory("${ACS_CONSUMER_FSW_SOURCE_DIR}" acs_fsw)
  set(ACS_CONSUMER_HOW "add_subdirectory")
else()
  find_package(acs_fsw CONFIG REQUIRED)
  set(ACS_CONSUMER_HOW "find_package (${acs_fsw_DIR})")
endif()
message(STATUS "acs_consumer: acs::fsw via ${ACS_CONSUMER_HOW}")

add_executable(acs_consumer main.cpp)
target_link_libraries(acs_consumer PRIVATE acs::fsw)
target_compile_options(acs_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)

if(CMAKE_CROSSCOMPILING)
  # A bare-metal executable needs start-up code and system-call stubs from somewhere; this
  # consumer only shows that acs::fsw links into a target executable, so it takes newlib's
  # stock ones (a real target build brings its own, like tests/target does).
  target_link_options(acs_consumer PRIVATE --specs=nosys.specs)
  set_target_properties(acs_consumer PROPERTIES SUFFIX ".elf")
else()
  enable_testing()
  add_test(NAME acs_consumer COMMAND acs_consumer)
endif()
