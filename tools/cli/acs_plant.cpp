// acs-plant: the SIL plant process. The plant and the scenario of sim/, the FSW reached over
// DDS; it plays ground (publishes the target), or flies free for an operator.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <type_traits>

#include "acs/bus/dds_link.hpp"
#include "acs/sim/csm_plant.hpp"
#include "acs/sim/ideal_plant.hpp"
#include "bus_options.hpp"
#include "spread.hpp"
#include "trial_runs.hpp"

namespace fs = std::filesystem;
using namespace acs;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  tools::ControllerFlags controller;
  tools::TrialFlags trials;
  bool trials_given = false;
  tools::BusFlags bus;
  fs::path out;
  bus::LinkTimeouts timeouts;
  unsigned repeat = 1;
  bool free_flight = false;
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "The SIL plant: integrates the rigid body, publishes acs/state and the target, "
      "and takes acs/torque from acs-fsw over DDS (--vehicle csm: acs/imu and acs/jets, "
      "the same --vehicle as acs-fsw's). Controller flags only label the summary; the FSW "
      "process decides."};
  app.name("acs-plant");
  tools::addVehicleFlags(app, o.controller);
  tools::addControllerFlags(app, o.controller, false);
  CLI::Option* trials = tools::addTrialFlags(app, o.trials);
  tools::addBusFlags(app, o.bus);
  app.add_option("--out", o.out, "Write DIR/<run>.csv and DIR/summary.csv")
      ->check(tools::nonEmptyPath());
  std::optional<double> timeout_s;
  std::optional<double> discovery_s;
  app.add_option("--timeout-s", timeout_s,
                 "Every wait [s] (default: 10 s to find the FSW, 2 s per torque)")
      ->check(tools::numberIn(0.001, 3600.0, true));
  app.add_option("--discovery-timeout-s", discovery_s,
                 "The wait to find the FSW [s], overriding --timeout-s for that wait")
      ->check(tools::numberIn(0.001, 3600.0, true));
  app.add_option("--repeat", o.repeat, "Run the selected trials this many times (a soak)")
      ->check(tools::wholeNumberIn(1, 1000000))
      ->capture_default_str();
  CLI::Option* free = tools::addFlag(
      app, "--free-flight", o.free_flight,
      "With --mode realtime: fly from rest at the identity until SIGINT/SIGTERM, no trial "
      "and no target from here (ground commands the FSW)");
  free->excludes(trials)->excludes("--target-euler-deg")->excludes("--repeat")->excludes("--out");
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return rc;
  }
  o.trials_given = trials->count() > 0;
  if (const std::string e = tools::applyVehicle(app, o.controller, &o.trials); !e.empty()) {
    return tools::usageError(app, e);
  }
  o.timeouts.discovery = bus::Seconds(discovery_s.value_or(timeout_s.value_or(10.0)));
  o.timeouts.torque = bus::Seconds(timeout_s.value_or(2.0));
  if (o.free_flight && o.bus.mode != bus::RunMode::RealTime) {
    return tools::usageError(app, "--free-flight needs --mode realtime");
  }
  if (o.free_flight && o.controller.vehicle == tools::VehicleChoice::Csm) {
    return tools::usageError(app, "--free-flight flies the ideal vehicle only, not --vehicle csm");
  }
  if (const std::string e = o.trials.timingError(); !e.empty()) {
    return tools::usageError(app, e);
  }
  if (const std::string e = o.trials.loadScript(); !e.empty()) {
    return tools::usageError(app, e);
  }
  return std::nullopt;
}

// One line per run as it ends: round trips (lockstep) or lateness and jitter (real time).
template <class Vehicle>
void printRun(const sim::RunSpec& spec, const sim::TrialResult& r, bus::DdsLinkOf<Vehicle>& link,
              const bus::RealTimeLinkOf<Vehicle>* realtime, double elapsed_s) {
  const auto steps = static_cast<unsigned long long>(r.outcome.steps);
  if (realtime != nullptr) {
    const tools::Spread latency = tools::spreadOf(realtime->latenciesUs());
    const tools::Spread jitter = tools::spreadOf(realtime->jittersUs());
    std::printf(
        "%-8s realtime: %llu late torques of %llu; latency median %.0f us p99 %.0f us "
        "max %.0f us; publish jitter median %.0f us p99 %.0f us max %.0f us; run %.2f s\n",
        spec.name.c_str(), static_cast<unsigned long long>(realtime->lateTorques()), steps,
        latency.median, latency.p99, latency.max, jitter.median, jitter.p99, jitter.max, elapsed_s);
  } else {
    const tools::Spread rt = tools::spreadOf(link.roundTripsUs());
    std::printf(
        "%-8s lockstep: %llu steps; round trip median %.0f us p99 %.0f us max %.0f us; "
        "run %.3f s\n",
        spec.name.c_str(), steps, rt.median, rt.p99, rt.max, elapsed_s);
  }
  std::fflush(stdout);  // one line per run as it ends, also into a pipe or file
}

// The selected trials, --repeat times, with run numbers unique across plant restarts, the
// vehicle's plant behind the vehicle's link.
template <class Vehicle, class Plant>
tools::TrialListResult runTrials(const Options& o, bus::DdsLinkOf<Vehicle>& link) {
  tools::TrialList list{{},
                        o.trials.timing(),
                        o.controller.component({}).controller,
                        std::random_device{}() & 0x7fffffffU,
                        o.out,
                        o.controller.platform_321};
  list.controller.error = o.controller.errorKinds().front();
  for (unsigned i = 0; i < o.repeat; ++i) {
    const std::vector<sim::RunSpec> selected = o.trials.runs(o.trials_given);
    list.runs.insert(list.runs.end(), selected.begin(), selected.end());
  }
  if (!o.out.empty()) {
    if (std::string e = tools::makeOutputDir(o.out); !e.empty()) {
      return {{}, tools::exit_code::kFailure, e};
    }
  }
  bus::RealTimeLinkOf<Vehicle> realtime(link, o.trials.rate_hz);
  auto start = Clock::now();
  std::vector<sim::ResponseRow> responses;
  const auto done = [&](const sim::RunSpec& spec, const sim::TrialResult& r) {
    const bool rt = o.bus.mode == bus::RunMode::RealTime;
    printRun<Vehicle>(spec, r, link, rt ? &realtime : nullptr,
                      std::chrono::duration<double>(Clock::now() - start).count());
    tools::reportResponses(spec.name, list.controller.error, link.takeResponses(), responses);
    link.clearRoundTrips();
    realtime.clearFigures();
    start = Clock::now();
  };
  tools::TrialListResult r = o.bus.mode == bus::RunMode::RealTime
                                 ? tools::runTrialList<Plant>(realtime, list, done)
                                 : tools::runTrialList<Plant>(link, list, done);
  if (r.error.empty()) {
    link.endService();  // every run completed: the FSW counts the last one completed too
  }
  if (r.error.empty() && !o.out.empty()) {
    r.error = tools::writeSummary(o.out / "summary.csv", r.rows);
    if (r.error.empty() && !o.trials.commands_file.empty()) {
      r.error = tools::writeResponses(o.out / "responses.csv", responses);
    }
    r.exit_code = r.error.empty() ? tools::exit_code::kOk : tools::exit_code::kFailure;
  }
  return r;
}

// Free flight has no target from the plant: ground commands the FSW itself.
struct FreeFlightLink {
  tools::StoppableLink<bus::RealTimeLink>& link;
  bool command(const TargetIn&) const { return true; }
  bool send(const CommandIn& c) { return link.send(c); }
  bool exchange(const StateIn& s, TorqueOut& c) { return link.exchange(s, c); }
};

// Free flight: from rest at the identity, in real time, until a stop signal.
int flyFree(const Options& o, bus::DdsLink& link) {
  bus::RealTimeLink realtime(link, o.trials.rate_hz);
  realtime.start();
  tools::StoppableLink<bus::RealTimeLink> stoppable(realtime);
  FreeFlightLink free{stoppable};
  sim::IdealPlant plant;
  const sim::Timing endless{o.trials.rate_hz, 1e12 / o.trials.rate_hz};
  const auto start = Clock::now();
  const sim::LoopOutcome outcome = sim::runClosedLoop(
      free, plant, std::random_device{}() & 0x7fffffffU, TargetIn{}, endless,
      [](const StateIn&, const TorqueOut&) {}, o.trials.script);
  if (!outcome.diverged) {
    link.endService();  // a stop signal is a free flight's end: its run completed
  }
  const tools::Spread latency = tools::spreadOf(realtime.latenciesUs());
  std::printf(
      "acs-plant: free flight ended by %s after %llu steps (%.1f s): %llu late torques; "
      "latency median %.0f us p99 %.0f us\n",
      outcome.diverged ? "divergence" : tools::signalName(tools::stopSignal()),
      static_cast<unsigned long long>(outcome.steps),
      std::chrono::duration<double>(Clock::now() - start).count(),
      static_cast<unsigned long long>(realtime.lateTorques()), latency.median, latency.p99);
  return outcome.diverged ? tools::exit_code::kDiverged : tools::exit_code::kOk;
}

// Finds the FSW of the vehicle, then flies the trials (or, ideal only, free).
template <class Vehicle, class Plant>
int fly(const Options& options) {
  bus::Participant participant(tools::busOptions(options.bus, "acs-plant"));
  bus::DdsLinkOf<Vehicle> link(participant, options.timeouts);
  if (!link.connect()) {
    std::cerr << "acs-plant: " << link.error() << '\n';
    return tools::exit_code::kNoPeer;
  }
  std::printf("acs-plant: domain %u, FSW found in %.3f s (discovery)\n", options.bus.domain,
              link.discoverySeconds());
  if constexpr (std::is_same_v<Vehicle, IdealVehicle>) {
    if (options.free_flight) {
      return flyFree(options, link);
    }
  }
  return tools::reportTrialList("acs-plant", runTrials<Vehicle, Plant>(options, link));
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const auto rc = parse(argc, argv, options)) {
    return *rc;
  }
  tools::catchStopSignals();
  return options.controller.vehicle == tools::VehicleChoice::Csm
             ? fly<CsmVehicle, sim::CsmPlant>(options)
             : fly<IdealVehicle, sim::IdealPlant>(options);
}
