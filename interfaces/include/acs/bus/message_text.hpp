// The bus messages as text, expanded from their declaration (acs/message_table.hpp and
// acs/bus/run_config_table.hpp): each IDL type with its fields' IDL types, units and
// meanings, and the IDL itself, which the build generates from these (acs-idl) before
// fastddsgen runs on it. Free of Fast DDS, for the generator and acs-dictionary's tables.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace acs::bus {

struct FieldText {
  std::string name;
  std::string idl_type;     //!< "unsigned long", "Vector3", …; an array's element type
  std::size_t length;       //!< an array's length, or 0 for a single value
  const char* unit;         //!< "" for a pure number
  const char* enumeration;  //!< the dictionary's enumeration naming its values, or nullptr
  const char* meaning;
  bool wire_only;  //!< on the wire only, filled by the bus (not in the fsw struct)
};

struct MessageText {
  const char* idl_type;  //!< the IDL type in module acs (the ICD's name for the message)
  const char* about;     //!< who sends it to whom, and what it is
  std::vector<FieldText> fields;
};

//! Every message type of the bus, in the IDL's order.
const std::vector<MessageText>& wireMessages();

//! The IDL of the bus (module acs): Quaternion and Vector3, then wireMessages().
std::string idlText();

}  // namespace acs::bus
