// The bus flags as the participant takes them, for the tools on the bus.
#pragma once

#include "acs/bus/participant.hpp"
#include "options.hpp"

namespace acs::tools {

inline bus::BusOptions busOptions(const BusFlags& flags, const char* name) {
  bus::BusOptions options;
  options.domain = flags.domain;
  options.name = name;
  options.interfaces = flags.interfaces;
  options.peers = flags.peers;
  return options;
}

}  // namespace acs::tools
