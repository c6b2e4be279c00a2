# The bus: IDL bindings generated at build time by fastddsgen, the mapping to fsw's plain
# messages, the participant and QoS, the plant-side link and the FSW node.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# The IDL is generated from the declaration of the messages (acs/message_table.hpp,
# acs/bus/run_config_table.hpp) by acs-idl, a host tool without Fast DDS; ICD.md shows it.
add_library(acs_message_text STATIC src/message_text.cpp)
target_include_directories(acs_message_text PUBLIC include)
target_link_libraries(acs_message_text PUBLIC acs::fsw PRIVATE acs_warnings)
add_executable(acs-idl src/acs_idl_main.cpp)
target_include_directories(acs-idl PRIVATE ${PROJECT_SOURCE_DIR}/tools/cli)
target_link_libraries(acs-idl PRIVATE acs_message_text acs_warnings)

set(ACS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ACS_IDL ${ACS_GEN_DIR}/acs.idl)
add_custom_command(
  OUTPUT ${ACS_IDL}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ACS_GEN_DIR}
  COMMAND acs-idl ${ACS_IDL}
  DEPENDS acs-idl
  COMMENT "Generating acs.idl from the declaration of the messages"
  VERBATIM)
set(ACS_GEN_SOURCES ${ACS_GEN_DIR}/acs.cxx ${ACS_GEN_DIR}/acsPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${ACS_GEN_SOURCES} ${ACS_GEN_DIR}/acs.h ${ACS_GEN_DIR}/acsPubSubTypes.h
  COMMAND ${FASTDDSGEN} -replace -cs -d ${ACS_GEN_DIR} ${ACS_IDL}
  DEPENDS ${ACS_IDL}
  COMMENT "Generating DDS bindings from acs.idl"
  VERBATIM)

# Generated code: not ours to warn about; its headers are included as system headers.
add_library(acs_idl STATIC ${ACS_GEN_SOURCES})
target_include_directories(acs_idl SYSTEM PUBLIC ${ACS_GEN_DIR})
target_link_libraries(acs_idl PUBLIC fastrtps fastcdr)

add_library(acs_bus STATIC
  src/dds_link.cpp
  src/fsw_node.cpp
  src/inbox.cpp
  src/participant.cpp
  src/roster.cpp
  src/run_config.cpp
  src/wire.cpp)
add_library(acs::bus ALIAS acs_bus)
target_include_directories(acs_bus PUBLIC include)
target_link_libraries(acs_bus PUBLIC acs_idl acs::fsw PRIVATE acs::dictionary_text acs_warnings)

# The topic table alone (topics.hpp, free of Fast DDS), for the ground's core.
add_library(acs_bus_topics INTERFACE)
target_include_directories(acs_bus_topics INTERFACE include)

# The ground console's bridge (acs-ground): its DDS-free core and its bus adapter.
add_subdirectory(ground)
