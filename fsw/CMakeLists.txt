# The flight library. Builds on its own (add_subdirectory(fsw) from a user's project, or
# as a top-level project for a target build) and as part of the whole tree.
cmake_minimum_required(VERSION 3.22)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(acs_fsw VERSION 0.1.0 LANGUAGES CXX)
  # Stand-alone with no build type, CMake would build without optimization and with Eigen's
  # assertions: flight code is built Release unless asked otherwise.
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
    message(STATUS "acs_fsw: no CMAKE_BUILD_TYPE given, building Release (optimized, asserts off)")
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(acs_fsw STATIC
  src/commands.cpp
  src/component.cpp
  src/component_core.cpp
  src/modes.cpp
  src/platform_planner.cpp
  src/controller.cpp
  src/csm_gains.cpp
  src/csm_vehicle.cpp
  src/eigen_assert.cpp
  src/events.cpp
  src/imu_attitude.cpp
  src/jet_fdir.cpp
  src/jet_selection.cpp
  src/phase_plane.cpp
  src/rate_observer.cpp
  src/rcs.cpp
  src/reference.cpp
  src/so3.cpp)
add_library(acs::fsw ALIAS acs_fsw)
target_compile_features(acs_fsw PUBLIC cxx_std_17)
target_include_directories(acs_fsw PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(acs_fsw PUBLIC Eigen3::Eigen)
# Flight rules, for the library's own objects only: no exceptions, no RTTI, no guard locks.
target_compile_options(acs_fsw PRIVATE
  -Wall -Wextra -Wpedantic -Werror
  -fno-exceptions -fno-rtti -fno-threadsafe-statics
  # sqrt as one instruction, not libm's errno wrapper (the same IEEE result).
  -fno-math-errno)
set_target_properties(acs_fsw PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE OFF)

# ---- The dictionary's words, for the ground --------------------------------------------
# Names, meanings and units of the operations dictionary, expanded from the same declaration
# as the flight's tables (include/acs/dictionary_table.hpp) but in a header of their own, for
# host tools only: acs-dictionary, the FSW node's log, the command scripts. The flight library
# carries none of these strings (the test acs_fsw_no_dictionary_text checks its archive).
add_library(acs_dictionary_text INTERFACE)
add_library(acs::dictionary_text ALIAS acs_dictionary_text)
target_include_directories(acs_dictionary_text INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/dictionary_text/include>)
target_link_libraries(acs_dictionary_text INTERFACE acs_fsw)

# ---- Install and CMake package ---------------------------------------------------------
# cmake --install <build> [--prefix P] installs the library, its headers and the package
# acs_fsw, so a user's build (host or target, one prefix per architecture) does
#   find_package(acs_fsw CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE acs::fsw)
option(ACS_FSW_INSTALL "Install rules and the exported CMake package of acs_fsw" ON)
if(ACS_FSW_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  if(DEFINED acs_fsw_VERSION)
    set(ACS_FSW_VERSION "${acs_fsw_VERSION}")
  else()
    set(ACS_FSW_VERSION 0.1.0)  # keep equal to project(acs_fsw VERSION) above
  endif()
  set(ACS_FSW_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/acs_fsw")

  set_target_properties(acs_fsw PROPERTIES EXPORT_NAME fsw)  # acs::fsw, as in the tree
  # The include directory of the package comes from INSTALL_INTERFACE above.
  install(TARGETS acs_fsw EXPORT acs_fswTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(DIRECTORY include/acs DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
    FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT acs_fswTargets NAMESPACE acs:: FILE acs_fswTargets.cmake
    DESTINATION "${ACS_FSW_PACKAGE_DIR}")

  configure_package_config_file(cmake/acs_fswConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/acs_fswConfig.cmake"
    INSTALL_DESTINATION "${ACS_FSW_PACKAGE_DIR}")
  # Not ARCH_INDEPENDENT: a host package (8-byte pointers) is never taken for a 32-bit target.
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/acs_fswConfigVersion.cmake"
    VERSION "${ACS_FSW_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/acs_fswConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/acs_fswConfigVersion.cmake"
    DESTINATION "${ACS_FSW_PACKAGE_DIR}")
endif()
