// acs-fsw: the FSW host process. The flight component behind an executive on the DDS bus.
#include <iostream>

#include "acs/bus/fsw_node.hpp"
#include "bus_options.hpp"
#include "exit_codes.hpp"
#include "fsw_flags.hpp"
#include "stop.hpp"

using namespace acs;

namespace {

using Options = tools::FswFlags;

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "The FSW process: flies each run with the configuration its plant declares on "
      "acs/run_config, answers each acs/state with the acs/torque of the same (run, step) "
      "(--vehicle csm: each acs/imu with the acs/jets; the same --vehicle as acs-plant's) "
      "(or, with --mode realtime, steps at the run's rate on the newest state), publishes "
      "acs/telemetry every step. The controller and vehicle flags are the defaults a free "
      "flight flies (acs-plant --free-flight); with --runs, a plant lost before a run's last "
      "step is a failure, exit 4."};
  app.name("acs-fsw");
  tools::addFswFlags(app, o);
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return rc;
  }
  if (const std::string e = tools::applyFswFlags(app, o); !e.empty()) {
    return tools::usageError(app, e);
  }
  const bool csm = o.controller.vehicle == tools::VehicleChoice::Csm;
  if ((csm ? CsmDapComponent().configure(o.serve.defaults)
           : AttitudeControlComponent().configure(o.serve.defaults)) != Status::Ok) {
    return tools::usageError(app, "the controller configuration was rejected");
  }
  return std::nullopt;
}

int report(const Options& o, const bus::FswNodeReport& r) {
  std::cerr << "acs-fsw: domain " << o.bus.domain << ", " << bus::summaryOf(r) << '\n';
  return o.serve.runs > 0 && r.runs_aborted > 0 ? tools::exit_code::kStalled
                                                : tools::exit_code::kOk;
}

// The vehicle's component behind its node, served until the runs are done or a stop signal.
template <class Vehicle>
int serve(const Options& options) {
  Component<Vehicle> component;
  component.configure(options.serve.defaults);
  bus::Participant participant(tools::busOptions(options.bus, "acs-fsw"));
  bus::FswNodeOf<Vehicle> node(participant, component);
  if (!participant.ok() || !node.ok()) {
    std::cerr << "acs-fsw: " << (participant.ok() ? node.error() : participant.error()) << '\n';
    return tools::exit_code::kFailure;
  }
  return report(options, node.serve(options.serve, tools::stopFlag()));
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const auto rc = parse(argc, argv, options)) {
    return *rc;
  }
  tools::catchStopSignals();
  return options.controller.vehicle == tools::VehicleChoice::Csm ? serve<CsmVehicle>(options)
                                                                 : serve<IdealVehicle>(options);
}
