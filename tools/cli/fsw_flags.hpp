// The flags of an FSW on the bus, for acs-fsw and acs-agent (which serves the target image
// with the same node): vehicle, controller and bus flags, --runs, --quiet.
#pragma once

#include <iostream>
#include <string>

#include "acs/bus/fsw_node.hpp"
#include "options.hpp"

namespace acs::tools {

struct FswFlags {
  ControllerFlags controller;
  BusFlags bus;
  bus::FswNodeOptions serve;
  bool quiet = false;
};

inline void addFswFlags(CLI::App& app, FswFlags& f) {
  addVehicleFlags(app, f.controller);
  addControllerFlags(app, f.controller, false);
  addBusFlags(app, f.bus);
  app.add_option("--runs", f.serve.runs,
                 "Exit after this many completed runs (0: until SIGINT/SIGTERM)")
      ->check(wholeNumberIn(0, 1000000000))
      ->capture_default_str();
  addFlag(app, "--quiet", f.quiet, "No log of run starts and mode changes on stderr");
}

//! After parsing: the vehicle's defaults, the free flight's configuration, the mode and the
//! log; why the flags do not fit the vehicle, or "".
inline std::string applyFswFlags(const CLI::App& app, FswFlags& f) {
  if (std::string e = applyVehicle(app, f.controller, nullptr); !e.empty()) {
    return e;
  }
  f.serve.defaults = f.controller.component(f.controller.errorKinds().front());
  f.serve.mode = f.bus.mode;
  f.serve.log = f.quiet ? nullptr : &std::cerr;
  return "";
}

}  // namespace acs::tools
