# Host side of the processor-in-the-loop comparison: acs-pil-record
# records the inputs of the study's trials for the Cortex-M7 image and compares the image's
# output with the host. Built in the host build (hooked from tests/CMakeLists.txt with
# `add_subdirectory(target/host)`); the cortex-m7 build finds it in ACS_HOST_BIN
# (default build/bin) to generate its table and to compare.
add_executable(acs-pil-record pil_record.cpp)
target_link_libraries(acs-pil-record PRIVATE acs::sim acs_warnings)

# The replay protocol itself, on the host: the recorded inputs stepped into a fresh
# component as the target image does must give the host's closed-loop torques bit for bit,
# and the host's log parser and comparison must accept the host's own output.
add_test(NAME acs_pil_record_selfcheck COMMAND acs-pil-record selfcheck)
