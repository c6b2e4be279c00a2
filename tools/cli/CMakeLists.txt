# The host tools users run. One options module defines the shared flags.
find_package(CLI11 CONFIG QUIET)
add_library(acs_options STATIC options.cpp output.cpp spread.cpp stop.cpp trial_runs.cpp)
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
if(ACS_SANITIZE)
  # No test runs the benchmark: the sanitizer build leaves it to an explicit --target.
  set_target_properties(acs-bench PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

# The sweep's ranks talk MPI (OpenMPI from Debian); only its sweep_world module includes mpi.h.
find_package(Threads REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: MPI's C++ bindings are deprecated
find_package(MPI COMPONENTS CXX)
acs_optional_part(MPI_CXX_FOUND "acs-sweep and the study tests"
                  "MPI (openmpi-bin, libopenmpi-dev: tools/robustness installs them)")
if(MPI_CXX_FOUND)
  add_executable(acs-sweep acs_sweep.cpp sweep_options.cpp sweep_output.cpp sweep_run.cpp
                           sweep_sample.cpp sweep_workers.cpp sweep_world.cpp)
  target_link_libraries(acs-sweep PRIVATE acs_options acs_warnings Threads::Threads MPI::MPI_CXX)
endif()

add_executable(acs-fsw acs_fsw.cpp)
target_link_libraries(acs-fsw PRIVATE acs_options acs::bus acs_warnings)

# The target image (acs-fsw-m7) on the bus through its serial link.
add_executable(acs-agent acs_agent.cpp agent_link.cpp)
target_link_libraries(acs-agent PRIVATE acs_options acs::bus acs::link acs_warnings)

add_executable(acs-plant acs_plant.cpp)
target_link_libraries(acs-plant PRIVATE acs_options acs::bus acs_warnings)

add_executable(acs-bus-bench acs_bus_bench.cpp)
target_link_libraries(acs-bus-bench PRIVATE acs_options acs::bus acs_warnings)

# The operations dictionary of the flight code, as JSON for the ground side.
find_package(nlohmann_json 3 REQUIRED)
add_executable(acs-dictionary acs_dictionary.cpp)
target_link_libraries(acs-dictionary PRIVATE acs_options acs::dictionary_text acs_message_text
                                             nlohmann_json::nlohmann_json
                                             acs_warnings)

# The ground console's bridge; it serves the page assembled in the build tree
# (tools/console-page: its files and its npm packages' files).
find_program(NPM npm)
acs_optional_part(NPM "acs-ground, the console page and its tests"
                  "npm (nodejs: tools/console installs it)")
if(NPM)
  add_executable(acs-ground acs_ground.cpp ground_flags.cpp)
  target_link_libraries(acs-ground PRIVATE acs_options acs::ground_bus acs_warnings)
  target_compile_definitions(acs-ground PRIVATE
    ACS_CONSOLE_PAGE_DIR="${CMAKE_BINARY_DIR}/console-page")
  include(${PROJECT_SOURCE_DIR}/tools/console-page/page.cmake)
  add_dependencies(acs-ground acs-console-page)
endif()
