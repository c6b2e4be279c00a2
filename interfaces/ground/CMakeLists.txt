# The ground console's bridge (README.md beside this file): a core free of Fast DDS (JSON
# forms and schemas, MCAP, replay, the feed, the command decoder and dictionary, the HTTP and
# WebSocket server) and the bus adapter, the only part that links acs_bus. A library apart
# from acs_bus, so that the flight and plant tools need neither Boost nor nlohmann-json.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

add_library(acs_ground STATIC
  src/access.cpp
  src/command.cpp
  src/command_tracker.cpp
  src/feed.cpp
  src/history.cpp
  src/json.cpp
  src/mcap.cpp
  src/page_files.cpp
  src/replay.cpp
  src/server.cpp
  src/transport.cpp)
add_library(acs::ground ALIAS acs_ground)
target_include_directories(acs_ground PUBLIC include)
target_link_libraries(acs_ground PUBLIC acs::fsw acs_bus_topics nlohmann_json::nlohmann_json
                                 Boost::headers Threads::Threads
                                 PRIVATE acs::dictionary_text acs_warnings)

add_library(acs_ground_bus STATIC src/app.cpp src/bus.cpp)
add_library(acs::ground_bus ALIAS acs_ground_bus)
target_link_libraries(acs_ground_bus PUBLIC acs_ground acs_bus PRIVATE acs_warnings)

# acs_require_no_dds(TARGET): a configure error when TARGET's link closure reaches the bus
# library or Fast DDS, so that what is meant to build without Fast DDS stays so.
function(acs_require_no_dds target)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo item)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(item IN_LIST seen OR NOT TARGET ${item})
      if(item MATCHES "fastrtps|fastcdr|fastdds")
        message(FATAL_ERROR "${target} links ${item}: it must build without Fast DDS")
      endif()
      continue()
    endif()
    list(APPEND seen ${item})
    get_target_property(aliased ${item} ALIASED_TARGET)
    if(aliased)
      set(item ${aliased})
    endif()
    if(item MATCHES "^(acs_bus|acs_idl|fastrtps|fastcdr)$")
      message(FATAL_ERROR "${target} links ${item}: it must build without Fast DDS")
    endif()
    get_target_property(interface ${item} INTERFACE_LINK_LIBRARIES)
    get_target_property(type ${item} TYPE)
    set(direct "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${item} LINK_LIBRARIES)
    endif()
    foreach(next IN LISTS interface direct)
      if(next AND NOT next MATCHES "-NOTFOUND$")
        list(APPEND todo ${next})
      endif()
    endforeach()
  endwhile()
endfunction()
acs_require_no_dds(acs_ground)
