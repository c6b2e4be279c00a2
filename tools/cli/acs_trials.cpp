// acs-trials: the study's trials in one process, the component stepped directly; for the
// csm vehicle also each run's rate-estimator error (DIR/rate_estimator.csv).
#include <filesystem>
#include <iostream>

#include "acs/csm_vehicle.hpp"
#include "acs/sim/csm_study.hpp"
#include "acs/sim/direct_link.hpp"
#include "acs/sim/responses.hpp"
#include "acs/sim/summary.hpp"
#include "options.hpp"
#include "trial_runs.hpp"

namespace fs = std::filesystem;
using namespace acs;

namespace {

struct Options {
  tools::ControllerFlags controller;
  tools::TrialFlags trials;
  bool trials_given = false;
  bool all_configs = false;
  fs::path out;
};

std::optional<int> parse(int argc, char** argv, Options& o) {
  CLI::App app{
      "Runs the study's trials in process: the FSW component stepped directly by the "
      "closed loop, the plant integrated with RK4 on SO(3). --vehicle csm flies them as "
      "trapezoidal slews on the RCS jets with the IMU (10 Hz, 300 s by default)."};
  app.name("acs-trials");
  tools::addVehicleFlags(app, o.controller);
  tools::addControllerFlags(app, o.controller, true);
  CLI::Option* trials = tools::addTrialFlags(app, o.trials);
  std::string config;
  app.add_option("--config", config,
                 "'all' runs the eight study configurations {euler, manifold} x {fl on, off} x "
                 "{simplified, full}, one sub-folder each")
      ->check(CLI::IsMember({"all"}));
  app.add_option("--out", o.out, "Write DIR/<error>/<run>.csv and DIR/summary.csv")
      ->check(tools::nonEmptyPath());
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return rc;
  }
  o.trials_given = trials->count() > 0;
  o.all_configs = config == "all";
  if (const std::string e = tools::applyVehicle(app, o.controller, &o.trials); !e.empty()) {
    return tools::usageError(app, e);
  }
  if (const std::string e = o.trials.timingError(); !e.empty()) {
    return tools::usageError(app, e);
  }
  if (const std::string e = o.trials.loadScript(); !e.empty()) {
    return tools::usageError(app, e);
  }
  return std::nullopt;
}

// The eight study configurations, or the one the flags select.
std::vector<ComponentConfig> configurations(const Options& o) {
  std::vector<ComponentConfig> configs;
  for (ErrorKind kind : o.controller.errorKinds()) {
    if (!o.all_configs) {
      configs.push_back(o.controller.component(kind));
      continue;
    }
    for (bool fl : {true, false}) {
      for (DesignInertia inertia : {DesignInertia::Simplified, DesignInertia::Full}) {
        tools::ControllerFlags f = o.controller;
        f.feedback_linearization = fl;
        f.design_inertia = inertia;
        configs.push_back(f.component(kind));
      }
    }
  }
  return configs;
}

// What the runs wrote besides the trial CSVs: summary.csv, for the csm rate_estimator.csv, and
// with --commands responses.csv.
struct Written {
  tools::TrialListResult list;
  std::vector<sim::RateErrorRow> rates;
  std::vector<sim::ResponseRow> responses;
};

// The files of a set of runs into DIR (responses.csv only in a configuration's own folder);
// the error line, or empty.
std::string writeFiles(const Options& o, const fs::path& dir, const Written& w) {
  std::string e = tools::writeSummary(dir / "summary.csv", w.list.rows);
  if (e.empty() && !o.trials.commands_file.empty() && (dir != o.out || !o.all_configs)) {
    e = tools::writeResponses(dir / "responses.csv", w.responses);
  }
  if (e.empty() && o.controller.vehicle == tools::VehicleChoice::Csm) {
    e = tools::writeFile(dir / "rate_estimator.csv",
                         [&](std::ostream& out) { sim::writeRateErrorCsv(out, w.rates); });
  }
  return e;
}

void finish(const Options& o, const fs::path& dir, Written& w) {
  if (w.list.error.empty() && !o.out.empty()) {
    w.list.error = writeFiles(o, dir, w);
    w.list.exit_code = w.list.error.empty() ? tools::exit_code::kOk : tools::exit_code::kFailure;
  }
}

// One configuration's trials into DIR (its summary too when it is one of several), the rate
// estimate compared with the truth at every row.
template <class Component, class Plant>
Written runConfiguration(const Options& o, const ComponentConfig& c) {
  Component component;
  if (component.configure(c) != Status::Ok) {
    return {{{}, tools::exit_code::kUsage, "the controller configuration was rejected"}, {}, {}};
  }
  const fs::path dir = o.all_configs ? o.out / sim::configurationName(c.controller) : o.out;
  tools::TrialList list{o.trials.runs(o.trials_given), o.trials.timing(), c.controller, 1, {},
                        o.controller.platform_321,     o.trials.failures};
  if (!o.out.empty()) {
    list.csv_dir = dir / sim::name(c.controller.error);
    if (std::string e = tools::makeOutputDir(list.csv_dir); !e.empty()) {
      return {{{}, tools::exit_code::kFailure, e}, {}, {}};
    }
  }
  std::vector<sim::ResponseRow> answers;  // of the run in progress
  const auto answered = [&answers, &c](const CommandResponse& r, bool queue_full) {
    answers.push_back({{}, c.controller.error, r, queue_full});
  };
  sim::DirectLink<Component, decltype(answered)> link(component, answered);
  sim::RateErrorAccumulator rate;
  Written w;
  w.list = tools::runTrialList<Plant>(
      link, list,
      [&](const sim::RunSpec& spec, const sim::TrialResult&) {
        w.rates.push_back({spec.name, c.controller.error, rate.result()});
        rate.reset();
        tools::reportResponses(spec.name, answers, w.responses);
      },
      [&](const StateIn& truth) { rate.add(link.telemetry(), truth.omega_BN_B); });
  if (o.all_configs) {
    finish(o, dir, w);
  }
  return w;
}

Written runConfiguration(const Options& o, const ComponentConfig& c) {
  return o.controller.vehicle == tools::VehicleChoice::Csm
             ? runConfiguration<CsmDapComponent, sim::CsmPlant>(o, c)
             : runConfiguration<AttitudeControlComponent, sim::IdealPlant>(o, c);
}

tools::TrialListResult run(const Options& o) {
  Written all;
  for (const ComponentConfig& c : configurations(o)) {
    Written w = runConfiguration(o, c);
    all.list.rows.insert(all.list.rows.end(), w.list.rows.begin(), w.list.rows.end());
    all.rates.insert(all.rates.end(), w.rates.begin(), w.rates.end());
    all.responses.insert(all.responses.end(), w.responses.begin(), w.responses.end());
    if (!w.list.error.empty()) {
      return {all.list.rows, w.list.exit_code, w.list.error};
    }
  }
  finish(o, o.out, all);
  return all.list;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const auto rc = parse(argc, argv, options)) {
    return *rc;
  }
  tools::catchStopSignals();
  return tools::reportTrialList("acs-trials", run(options));
}
