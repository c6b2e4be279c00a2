# The host simulation library: plant, scenario, metrics, trial CSV and the closed loop.
add_library(acs_sim STATIC
  src/dispersions.cpp
  src/metrics.cpp
  src/plant.cpp
  src/sampling.cpp
  src/scenario.cpp
  src/summary.cpp
  src/trial_csv.cpp)
add_library(acs::sim ALIAS acs_sim)
target_include_directories(acs_sim PUBLIC include)
target_link_libraries(acs_sim PUBLIC acs::fsw PRIVATE acs_warnings)
