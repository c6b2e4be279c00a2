// acs-ground's flags (tools/README.md, "acs-ground"), checked into the bridge's options.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "acs/ground/app.hpp"
#include "options.hpp"

namespace acs::tools {

struct GroundFlags {
  BusFlags bus;
  ground::GroundOptions options;
  std::string token_file;
  std::string record;
  std::string replay;
  std::string page_dir;
  std::string dictionary;
};

//! --listen, --port, --page-dir, --dictionary, --record, --replay, --replay-speed,
//! --token-file, --origin, --history-s, --command-timeout-s and the bus flags.
void addGroundFlags(CLI::App& app, GroundFlags& flags);

//! Completes flags.options; "" or the usage error (one line) found after parsing.
std::string finishGroundFlags(GroundFlags& flags);

}  // namespace acs::tools
