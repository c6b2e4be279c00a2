// acs-plant: the SIL plant process. The plant and the scenario of sim/, the FSW reached over
// DDS; it plays ground (publishes the target), or flies free for an operator.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <type_traits>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "acs/bus/dds_link.hpp"
#include "acs/bus/wire.hpp"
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
  double late_budget = 0.2;  //!< real time: the fraction of a run's periods that may be late
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "The SIL plant: integrates the rigid body, publishes acs/state and the target, "
      "and takes acs/torque from acs-fsw over DDS (--vehicle csm: acs/imu and acs/jets, "
      "the same --vehicle as acs-fsw's). It declares each run's configuration (vehicle, "
      "controller and trial flags) to the FSW, which flies it or refuses the run (exit 3)."};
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
      "With --mode realtime: fly from rest at the platform's zero (the identity for the ideal "
      "vehicle) until SIGINT/SIGTERM, no trial "
      "and no target from here (ground commands the FSW)");
  free->excludes(trials)->excludes("--target-euler-deg")->excludes("--repeat")->excludes("--out");
  CLI::Option* budget =
      app.add_option("--late-budget", o.late_budget,
                     "With --mode realtime: the fraction of a run's periods whose torque may be "
                     "late; a run over it is degraded (exit 6)")
          ->check(tools::numberIn(0.0, 1.0, true))
          ->capture_default_str();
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
  if (budget->count() > 0 && o.bus.mode != bus::RunMode::RealTime) {
    return tools::usageError(app, "--late-budget needs --mode realtime");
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

// The configuration this plant declares for its runs (ICD.md, "Run configuration"); with
// fsw_defaults (free flight) the FSW's own controller settings.
bus::RunConfig runConfig(const Options& o, const sim::Timing& timing, bool fsw_defaults) {
  bus::RunConfig c;
  c.vehicle = o.controller.vehicle == tools::VehicleChoice::Csm ? bus::VehicleKind::Csm
                                                                : bus::VehicleKind::Ideal;
  c.fsw_defaults = fsw_defaults;
  c.component = o.controller.component(o.controller.errorKinds().front());
  c.rate_hz = timing.rate_hz;
  c.last_step = timing.lastStep();
  c.script_commands = static_cast<std::uint32_t>(o.trials.script.size());
  bus::Fnv1a64 script;
  for (const sim::ScriptedCommand& command : o.trials.script) {
    bus::addToScriptDigest(script, command.step, command.command);
  }
  c.script_digest = script.value();
  return c;
}

// Declares each run's configuration before its target. runTrialList numbers its runs
// first_run, first_run + 1, … (trial_runs.hpp), and so does this; the link refuses a state of
// any other run.
template <class Link>
class DeclaringLink {
 public:
  DeclaringLink(Link& link, const bus::RunConfig& first) : link_(link), next_(first) {}
  bool command(const TargetIn& target) {
    const bool ok = link_.declare(next_) && link_.command(target);
    ++next_.run;
    return ok;
  }
  bool send(const CommandIn& command) { return link_.send(command); }
  template <class Sample, class Command>
  bool exchange(const Sample& sample, Command& command) {
    return link_.exchange(sample, command);
  }
  const std::string& error() const { return link_.error(); }

 private:
  Link& link_;
  bus::RunConfig next_;
};

// Real time: each run's late torques against the budget.
struct Lateness {
  std::vector<std::uint64_t> late;  //!< per completed run
  std::vector<std::uint64_t> periods;
  double budget = 0.0;
  bool over(std::size_t i) const {
    return static_cast<double>(late[i]) > budget * static_cast<double>(periods[i]);
  }
  std::size_t degraded() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < late.size(); ++i) {
      n += over(i) ? 1 : 0;
    }
    return n;
  }
};

// summary.csv of a real-time list: the rows of acs-trials' with late_torques, periods and
// degraded (1: over the budget) appended.
std::string writeRealtimeSummary(const fs::path& file, const std::vector<sim::SummaryRow>& rows,
                                 const Lateness& lateness) {
  std::ostringstream text;
  sim::writeSummaryCsv(text, rows);
  std::istringstream lines(text.str());
  tools::OutputFile out(file);
  std::string line;
  for (std::size_t i = 0; out.ok() && std::getline(lines, line); ++i) {
    out.stream() << line
                 << (i == 0 ? ",late_torques,periods,degraded"
                            : "," + std::to_string(lateness.late[i - 1]) + "," +
                                  std::to_string(lateness.periods[i - 1]) + "," +
                                  (lateness.over(i - 1) ? "1" : "0"))
                 << '\n';
  }
  if (out.ok()) {
    out.commit();
  }
  return out.error();
}

// The selected trials, --repeat times, with run numbers unique across plant restarts, the
// vehicle's plant behind the vehicle's link, each run declared to the FSW.
template <class Vehicle, class Plant>
tools::TrialListResult runTrials(const Options& o, bus::DdsLinkOf<Vehicle>& link) {
  tools::TrialList list{{},
                        o.trials.timing(),
                        o.controller.component({}).controller,
                        std::random_device{}() & 0x7fffffffU,
                        o.out,
                        o.controller.platform_321,
                        o.trials.failures};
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
  bus::RunConfig first = runConfig(o, list.timing, false);
  first.run = list.first_run;
  bus::RealTimeLinkOf<Vehicle> realtime(link, o.trials.rate_hz);
  const bool rt = o.bus.mode == bus::RunMode::RealTime;
  Lateness lateness{{}, {}, o.late_budget};
  auto start = Clock::now();
  std::vector<sim::ResponseRow> responses;
  const auto done = [&](const sim::RunSpec& spec, const sim::TrialResult& r) {
    printRun<Vehicle>(spec, r, link, rt ? &realtime : nullptr,
                      std::chrono::duration<double>(Clock::now() - start).count());
    tools::reportResponses(spec.name, list.controller.error, link.takeResponses(), responses);
    lateness.late.push_back(realtime.lateTorques());
    lateness.periods.push_back(r.outcome.steps);
    link.clearRoundTrips();
    realtime.clearFigures();
    start = Clock::now();
  };
  DeclaringLink<bus::RealTimeLinkOf<Vehicle>> declaring_rt(realtime, first);
  DeclaringLink<bus::DdsLinkOf<Vehicle>> declaring(link, first);
  tools::TrialListResult r = rt ? tools::runTrialList<Plant>(declaring_rt, list, done)
                                : tools::runTrialList<Plant>(declaring, list, done);
  if (!r.error.empty() && link.refused()) {
    r.exit_code = tools::exit_code::kNoPeer;  // no FSW would fly the run: none to be had
    r.error = "run " + list.runs[r.rows.size()].name + " not flown: " + link.error();
  }
  if (r.error.empty()) {
    link.endService();  // every run completed: the FSW counts the last one completed too
  }
  if (r.error.empty() && !o.out.empty()) {
    r.error = rt ? writeRealtimeSummary(o.out / "summary.csv", r.rows, lateness)
                 : tools::writeSummary(o.out / "summary.csv", r.rows);
    if (r.error.empty() && !o.trials.commands_file.empty()) {
      r.error = tools::writeResponses(o.out / "responses.csv", responses);
    }
    r.exit_code = r.error.empty() ? tools::exit_code::kOk : tools::exit_code::kFailure;
  }
  if (r.error.empty() && rt && lateness.degraded() > 0) {
    r.exit_code = tools::exit_code::kDegraded;
  }
  return r;
}

// Free flight has no target from the plant: ground commands the FSW itself.
template <class Vehicle>
struct FreeFlightLink {
  tools::StoppableLink<bus::RealTimeLinkOf<Vehicle>>& link;
  bool command(const TargetIn&) const { return true; }
  bool send(const CommandIn& c) { return link.send(c); }
  template <class Sample, class Command>
  bool exchange(const Sample& s, Command& c) {
    return link.exchange(s, c);
  }
};

// The csm's sample is the IMU's counts: its true state goes to the ground on acs/state, the
// ideal vehicle's sample is its state already.
class TruthWriter {
 public:
  TruthWriter(bus::Participant& participant, bool csm)
      : writer_(csm ? participant.writer(bus::TopicId::State) : nullptr) {}
  void write(const StateIn& truth) {
    if (writer_ != nullptr) {
      bus::wire::AttitudeState w = bus::toWire(truth);
      writer_->write(&w);
    }
  }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
};

// Free flight: from rest at the platform's zero, in real time, until a stop signal.
template <class Vehicle, class Plant>
int flyFree(const Options& o, bus::Participant& participant, bus::DdsLinkOf<Vehicle>& link) {
  bus::RealTimeLinkOf<Vehicle> realtime(link, o.trials.rate_hz);
  realtime.start();
  tools::StoppableLink<bus::RealTimeLinkOf<Vehicle>> stoppable(realtime);
  FreeFlightLink<Vehicle> free{stoppable};
  const Quat q_NP = fromEuler321(o.controller.platform_321);
  Plant plant = sim::trialPlant<Plant>(o.controller.platform_321, o.trials.failures,
                                       sim::RigidBodyState{q_NP, Vec3::Zero()});
  TruthWriter truth(participant, std::is_same_v<Vehicle, CsmVehicle>);
  const sim::Timing endless{o.trials.rate_hz, 1e12 / o.trials.rate_hz};
  bus::RunConfig config = runConfig(o, endless, true);
  config.run = std::random_device{}() & 0x7fffffffU;
  if (!link.declare(config)) {
    std::cerr << "acs-plant: free flight not flown: " << link.error() << '\n';
    return link.refused() ? tools::exit_code::kNoPeer : tools::exit_code::kStalled;
  }
  const auto start = Clock::now();
  const sim::LoopOutcome outcome = sim::runClosedLoop(
      free, plant, config.run, TargetIn{}, endless,
      [&](const typename Plant::Sample& sample, const typename Plant::Command&) {
        truth.write(sim::truthOf(plant.body().state(), sample));
      },
      o.trials.script);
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

// Finds the FSW of the vehicle, then flies the trials or free.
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
  if (options.free_flight) {
    return flyFree<Vehicle, Plant>(options, participant, link);
  }
  const tools::TrialListResult r = runTrials<Vehicle, Plant>(options, link);
  const int rc = tools::reportTrialList("acs-plant", r);
  if (r.exit_code == tools::exit_code::kDegraded) {
    std::printf(
        "acs-plant: degraded: a run's late torques went over --late-budget %s of its periods "
        "(summary.csv: late_torques, periods, degraded)\n",
        tools::human(options.late_budget).c_str());
  }
  return rc != tools::exit_code::kOk ? rc : r.exit_code;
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
