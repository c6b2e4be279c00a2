// acs-trials: the study's trials in one process, the component stepped directly.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "acs/sim/direct_link.hpp"
#include "acs/sim/summary.hpp"
#include "acs/sim/trial.hpp"
#include "options.hpp"

namespace fs = std::filesystem;
using namespace acs;

namespace {

// The eight study configurations of SPEC §6, or the one the flags select.
std::vector<ComponentConfig> configurations(const tools::ControllerFlags& flags, bool all) {
  std::vector<ComponentConfig> configs;
  if (!all) {
    for (ErrorKind kind : flags.errorKinds()) {
      configs.push_back(flags.component(kind));
    }
    return configs;
  }
  for (ErrorKind kind : {ErrorKind::Euler, ErrorKind::Manifold}) {
    for (bool fl : {true, false}) {
      for (DesignInertia inertia : {DesignInertia::Simplified, DesignInertia::Full}) {
        tools::ControllerFlags f = flags;
        f.feedback_linearization = fl;
        f.design_inertia = inertia;
        configs.push_back(f.component(kind));
      }
    }
  }
  return configs;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Runs the study's trials in process: the FSW component stepped directly by the "
      "closed loop, the plant integrated with RK4 on SO(3)."};
  app.name("acs-trials");
  tools::ControllerFlags controller;
  tools::TrialFlags trials;
  std::string out;
  std::string config;
  tools::addControllerFlags(app, controller, true);
  CLI::Option* trialsOption = tools::addTrialFlags(app, trials);
  app.add_option("--config", config,
                 "'all' runs the eight study configurations {euler, manifold} x {fl on, off} x "
                 "{simplified, full}, one sub-folder each")
      ->check(CLI::IsMember({"all"}));
  app.add_option("--out", out, "Write DIR/<error>/<run>.csv and DIR/summary.csv");
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  if (const std::string e = trials.timingError(); !e.empty()) {
    return tools::usageError(app, e);
  }

  const bool all = config == "all";
  const std::vector<sim::RunSpec> runs = trials.runs(trialsOption->count() > 0);
  const sim::Timing timing = trials.timing();
  std::vector<sim::SummaryRow> summary;
  for (const ComponentConfig& c : configurations(controller, all)) {
    AttitudeControlComponent component;
    if (component.configure(c) != Status::Ok) {
      return tools::usageError(app, "the controller configuration was rejected");
    }
    const fs::path dir = all ? fs::path(out) / sim::configurationName(c.controller) : fs::path(out);
    if (!out.empty()) {
      fs::create_directories(dir / sim::name(c.controller.error));
    }
    sim::DirectLink link(component);
    std::vector<sim::SummaryRow> rows;
    std::uint32_t run = 1;
    for (const sim::RunSpec& spec : runs) {
      std::ofstream csv;
      if (!out.empty()) {
        csv.open(dir / sim::name(c.controller.error) / (spec.name + ".csv"));
      }
      const sim::TrialResult r =
          sim::runTrial(link, run++, spec, timing, out.empty() ? nullptr : &csv);
      if (!out.empty() && !csv) {
        std::cerr << "acs-trials: cannot write " << (dir / sim::name(c.controller.error)) << '\n';
        return 1;
      }
      rows.push_back(sim::SummaryRow{spec.name, c.controller, spec.target_euler, r.metrics});
    }
    summary.insert(summary.end(), rows.begin(), rows.end());
    if (all && !out.empty()) {
      std::ofstream sub(dir / "summary.csv");
      sim::writeSummaryCsv(sub, rows);
    }
  }
  if (!out.empty()) {
    std::ofstream file(fs::path(out) / "summary.csv");
    sim::writeSummaryCsv(file, summary);
    if (!file) {
      std::cerr << "acs-trials: cannot write " << (fs::path(out) / "summary.csv") << '\n';
      return 1;
    }
  }
  sim::printSummaryTable(std::cout, summary);
  return 0;
}
