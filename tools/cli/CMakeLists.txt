# The host tools users run. One options module defines the shared flags.
find_package(CLI11 CONFIG QUIET)
add_library(acs_options STATIC options.cpp output.cpp)
# The bus's --mode vocabulary is a header of interfaces/ (no Fast DDS in it).
target_include_directories(acs_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${PROJECT_SOURCE_DIR}/interfaces/include)
target_link_libraries(acs_options PUBLIC acs::sim PRIVATE acs_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(acs_options PUBLIC CLI11::CLI11)
endif()

add_executable(acs-trials acs_trials.cpp)
target_link_libraries(acs-trials PRIVATE acs_options acs_warnings)

add_executable(acs-bench acs_bench.cpp)
target_link_libraries(acs-bench PRIVATE acs_options acs_warnings)

find_package(Threads REQUIRED)
add_executable(acs-sweep acs_sweep.cpp)
target_link_libraries(acs-sweep PRIVATE acs_options acs_warnings Threads::Threads)

add_executable(acs-fsw acs_fsw.cpp)
target_link_libraries(acs-fsw PRIVATE acs_options acs::bus acs_warnings)

add_executable(acs-plant acs_plant.cpp)
target_link_libraries(acs-plant PRIVATE acs_options acs::bus acs_warnings)

add_executable(acs-bus-bench acs_bus_bench.cpp)
target_link_libraries(acs-bus-bench PRIVATE acs_options acs::bus acs_warnings)

# The ground console's bridge; it serves the page assembled in the build tree
# (tools/console-page: its files and its npm packages' files).
add_executable(acs-ground acs_ground.cpp ground_flags.cpp)
target_link_libraries(acs-ground PRIVATE acs_options acs::ground acs_warnings)
target_compile_definitions(acs-ground PRIVATE
  ACS_CONSOLE_PAGE_DIR="${CMAKE_BINARY_DIR}/console-page")
include(${PROJECT_SOURCE_DIR}/tools/console-page/page.cmake)
add_dependencies(acs-ground acs-console-page)
