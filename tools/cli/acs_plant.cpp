// acs-plant: the SIL plant process. The plant and the scenario of sim/, the FSW reached over
// DDS; it plays ground (publishes the target).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "acs/bus/dds_link.hpp"
#include "acs/sim/summary.hpp"
#include "acs/sim/trial.hpp"
#include "options.hpp"

namespace fs = std::filesystem;
using namespace acs;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  CLI::App app{
      "The SIL plant: integrates the rigid body, publishes acs/state and the target, "
      "and takes acs/torque from acs-fsw over DDS. Controller flags only label the "
      "summary; the FSW process decides."};
  app.name("acs-plant");
  tools::ControllerFlags controller;
  tools::TrialFlags trials;
  tools::BusFlags bus;
  std::string out;
  std::optional<double> timeout_s;
  unsigned repeat = 1;
  tools::addControllerFlags(app, controller, false);
  CLI::Option* trialsOption = tools::addTrialFlags(app, trials);
  tools::addBusFlags(app, bus);
  app.add_option("--out", out, "Write DIR/<run>.csv and DIR/summary.csv");
  std::optional<double> discovery_timeout_s;
  app.add_option("--timeout-s", timeout_s,
                 "Every wait [s] (default: 10 s to find the FSW, 2 s per torque)")
      ->check(CLI::Range(0.001, 3600.0));
  app.add_option("--discovery-timeout-s", discovery_timeout_s,
                 "The wait to find the FSW [s], overriding --timeout-s for that wait")
      ->check(CLI::Range(0.001, 3600.0));
  app.add_option("--repeat", repeat, "Run the selected trials this many times (a soak)")
      ->check(CLI::Range(1U, 1000000U))
      ->capture_default_str();
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  if (const std::string e = trials.timingError(); !e.empty()) {
    return tools::usageError(app, e);
  }
  bus::LinkTimeouts timeouts;
  if (timeout_s) {
    timeouts.discovery = bus::Seconds(*timeout_s);
    timeouts.torque = bus::Seconds(*timeout_s);
  }
  if (discovery_timeout_s) {
    timeouts.discovery = bus::Seconds(*discovery_timeout_s);
  }
  bus::BusOptions options;
  options.domain = bus.domain;
  options.name = "acs-plant";
  options.interfaces = bus.interfaces;
  options.peers = bus.peers;
  bus::Participant participant(options);
  bus::DdsLink link(participant, timeouts);
  if (!link.connect()) {
    std::cerr << "acs-plant: " << link.error() << '\n';
    return 3;
  }
  std::printf("acs-plant: domain %u, FSW found in %.3f s (discovery)\n", bus.domain,
              link.discoverySeconds());
  if (!out.empty()) {
    fs::create_directories(out);
  }
  // Run numbers unique across plant restarts, so that one FSW resets for each new run.
  std::uint32_t run = std::random_device{}() & 0x7fffffffU;
  const ComponentConfig labels = controller.component(controller.errorKinds().front());
  const sim::Timing timing = trials.timing();
  std::vector<sim::SummaryRow> summary;
  std::vector<sim::RunSpec> runs;
  for (unsigned i = 0; i < repeat; ++i) {
    const std::vector<sim::RunSpec> selected = trials.runs(trialsOption->count() > 0);
    runs.insert(runs.end(), selected.begin(), selected.end());
  }
  for (const sim::RunSpec& spec : runs) {
    std::ofstream csv;
    if (!out.empty()) {
      csv.open(fs::path(out) / (spec.name + ".csv"));
    }
    std::ostream* rows = out.empty() ? nullptr : &csv;
    link.clearRoundTrips();
    const auto start = Clock::now();
    sim::TrialResult r;
    bus::RealTimeLink realtime(link, timing.rate_hz);
    if (bus.mode == bus::RunMode::RealTime) {
      r = sim::runTrial(realtime, ++run, spec, timing, rows);
    } else {
      r = sim::runTrial(link, ++run, spec, timing, rows);
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (!r.outcome.completed) {
      std::cerr << "acs-plant: run " << spec.name << " stalled at step " << r.outcome.steps << ": "
                << link.error() << '\n';
      return 4;
    }
    if (!out.empty() && !csv) {
      std::cerr << "acs-plant: cannot write " << (fs::path(out) / (spec.name + ".csv")) << '\n';
      return 1;
    }
    if (bus.mode == bus::RunMode::RealTime) {
      const tools::Spread latency = tools::spreadOf(realtime.latenciesUs());
      const tools::Spread jitter = tools::spreadOf(realtime.jittersUs());
      std::printf(
          "%-8s realtime: %llu late torques of %llu; latency median %.0f us p99 %.0f us "
          "max %.0f us; publish jitter median %.0f us p99 %.0f us max %.0f us; run %.2f s\n",
          spec.name.c_str(), static_cast<unsigned long long>(realtime.lateTorques()),
          static_cast<unsigned long long>(r.outcome.steps), latency.median, latency.p99,
          latency.max, jitter.median, jitter.p99, jitter.max, elapsed);
    } else {
      const tools::Spread rt = tools::spreadOf(link.roundTripsUs());
      std::printf(
          "%-8s lockstep: %llu steps; round trip median %.0f us p99 %.0f us max %.0f us; "
          "run %.3f s\n",
          spec.name.c_str(), static_cast<unsigned long long>(r.outcome.steps), rt.median, rt.p99,
          rt.max, elapsed);
    }
    std::fflush(stdout);  // one line per run as it ends, also into a pipe or file
    summary.push_back(sim::SummaryRow{spec.name, labels.controller, spec.target_euler, r.metrics});
  }
  if (!out.empty()) {
    std::ofstream file(fs::path(out) / "summary.csv");
    sim::writeSummaryCsv(file, summary);
  }
  sim::printSummaryTable(std::cout, summary);
  return 0;
}
