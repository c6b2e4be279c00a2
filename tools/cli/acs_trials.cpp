// acs-trials: the study's trials in one process, the component stepped directly.
#include <filesystem>
#include <iostream>

#include "acs/sim/direct_link.hpp"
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
      "closed loop, the plant integrated with RK4 on SO(3)."};
  app.name("acs-trials");
  tools::addControllerFlags(app, o.controller, true);
  CLI::Option* trials = tools::addTrialFlags(app, o.trials);
  std::string config;
  app.add_option("--config", config,
                 "'all' runs the eight study configurations {euler, manifold} x {fl on, off} x "
                 "{simplified, full}, one sub-folder each")
      ->check(CLI::IsMember({"all"}));
  app.add_option("--out", o.out, "Write DIR/<error>/<run>.csv and DIR/summary.csv");
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return rc;
  }
  o.trials_given = trials->count() > 0;
  o.all_configs = config == "all";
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

// One configuration's trials into DIR (its summary too when it is one of several).
tools::TrialListResult runConfiguration(const Options& o, const ComponentConfig& c) {
  AttitudeControlComponent component;
  if (component.configure(c) != Status::Ok) {
    return {{}, tools::exit_code::kUsage, "the controller configuration was rejected"};
  }
  const fs::path dir = o.all_configs ? o.out / sim::configurationName(c.controller) : o.out;
  tools::TrialList list{o.trials.runs(o.trials_given), o.trials.timing(), c.controller, 1, {}};
  if (!o.out.empty()) {
    list.csv_dir = dir / sim::name(c.controller.error);
    if (std::string e = tools::makeOutputDir(list.csv_dir); !e.empty()) {
      return {{}, tools::exit_code::kFailure, e};
    }
  }
  sim::DirectLink link(component);
  tools::TrialListResult r = tools::runTrialList(link, list, [](auto&&...) {});
  if (r.error.empty() && o.all_configs && !o.out.empty()) {
    r.error = tools::writeSummary(dir / "summary.csv", r.rows);
    r.exit_code = r.error.empty() ? tools::exit_code::kOk : tools::exit_code::kFailure;
  }
  return r;
}

tools::TrialListResult run(const Options& o) {
  tools::TrialListResult all;
  for (const ComponentConfig& c : configurations(o)) {
    tools::TrialListResult r = runConfiguration(o, c);
    all.rows.insert(all.rows.end(), r.rows.begin(), r.rows.end());
    if (!r.error.empty()) {
      return {all.rows, r.exit_code, r.error};
    }
  }
  if (!o.out.empty()) {
    all.error = tools::writeSummary(o.out / "summary.csv", all.rows);
    all.exit_code = all.error.empty() ? tools::exit_code::kOk : tools::exit_code::kFailure;
  }
  return all;
}

int report(const tools::TrialListResult& r) {
  if (!r.error.empty()) {
    std::cerr << "acs-trials: " << r.error << " (" << r.rows.size()
              << " runs completed; no summary written)\n";
    return r.exit_code;
  }
  sim::printSummaryTable(std::cout, r.rows);
  return tools::exit_code::kOk;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const auto rc = parse(argc, argv, options)) {
    return *rc;
  }
  tools::catchStopSignals();
  return report(run(options));
}
