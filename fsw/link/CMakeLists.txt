# The serial link's frame codec (frame.hpp, payloads.hpp): beside the flight library, not in
# it, so that acs_fsw's .text budget holds; the same source for the target image and the host
# agent, under the flight rules.
add_library(acs_link STATIC src/frame.cpp src/payloads.cpp)
add_library(acs::link ALIAS acs_link)
target_include_directories(acs_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(acs_link PUBLIC acs_fsw)
target_compile_options(acs_link PRIVATE
  -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti -fno-threadsafe-statics)
set_target_properties(acs_link PROPERTIES CXX_EXTENSIONS OFF)
# On the target the codec is built for size: it runs once per period, the law's code is the
# one that must be fast.
if(CMAKE_CROSSCOMPILING)
  target_compile_options(acs_link PRIVATE -Os)
endif()
