# The host simulation library: plant, the CSM's jets and IMU, scenario, metrics, trial CSV
# and the closed loop.
add_library(acs_sim STATIC
  src/command_script.cpp
  src/csm_plant.cpp
  src/csm_study.cpp
  src/dispersions.cpp
  src/imu.cpp
  src/metrics.cpp
  src/plant.cpp
  src/responses.cpp
  src/rcs_actuator.cpp
  src/sampling.cpp
  src/scenario.cpp
  src/summary.cpp
  src/trial_csv.cpp)
add_library(acs::sim ALIAS acs_sim)
target_include_directories(acs_sim PUBLIC include)
target_link_libraries(acs_sim PUBLIC acs::fsw PRIVATE acs::dictionary_text acs_warnings)
