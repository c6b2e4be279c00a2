// acs-fsw: the FSW host process. The flight component behind an executive on the DDS bus.
#include <csignal>
#include <iostream>

#include "acs/bus/fsw_node.hpp"
#include "options.hpp"

using namespace acs;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void requestStop(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The FSW process: answers each acs/state with the acs/torque of the same (run, "
      "step) (or, with --mode realtime, steps at a fixed rate on the newest state), "
      "publishes acs/telemetry every step. A new run number resets the component. "
      "--rate paces --mode realtime; --duration, only when given, is every run's length "
      "(with --runs, a plant lost before a run's last step is a failure, exit 4)."};
  app.name("acs-fsw");
  tools::ControllerFlags controller;
  tools::BusFlags bus;
  tools::TrialFlags timing;
  std::uint32_t runs = 0;
  bool quiet = false;
  tools::addControllerFlags(app, controller, false);
  tools::addBusFlags(app, bus);
  app.add_option("--runs", runs, "Exit after this many completed runs (0: until SIGINT/SIGTERM)")
      ->check(CLI::Range(0, 1000000000))
      ->capture_default_str();
  // --rate paces --mode realtime; --duration, when given, is every run's length: answering its
  // last step completes a run, and with --runs a plant lost before it is a failure (exit 4).
  CLI::Option* duration = tools::addTimingFlags(app, timing);
  app.add_flag("--quiet", quiet, "No log of run starts and mode changes on stderr");
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  AttitudeControlComponent component;
  if (component.configure(controller.component(controller.errorKinds().front())) != Status::Ok) {
    return tools::usageError(app, "the controller configuration was rejected");
  }
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);

  bus::BusOptions options;
  options.domain = bus.domain;
  options.name = "acs-fsw";
  options.interfaces = bus.interfaces;
  options.peers = bus.peers;
  bus::Participant participant(options);
  bus::FswNode node(participant, component);
  if (!participant.ok() || !node.ok()) {
    std::cerr << "acs-fsw: " << (participant.ok() ? node.error() : participant.error()) << '\n';
    return 1;
  }
  bus::FswNodeOptions serve;
  serve.mode = bus.mode;
  serve.rate_hz = timing.rate_hz;
  serve.runs = runs;
  if (duration->count() > 0) {
    if (const std::string e = timing.timingError(); !e.empty()) {
      return tools::usageError(app, e);
    }
    serve.last_step = timing.timing().lastStep();
  }
  serve.log = quiet ? nullptr : &std::cerr;
  const bus::FswNodeReport report = node.serve(serve, &g_stop);
  std::cerr << "acs-fsw: domain " << bus.domain << ", " << bus::summaryOf(report) << '\n';
  return runs > 0 && report.runs_aborted > 0 ? 4 : 0;
}
