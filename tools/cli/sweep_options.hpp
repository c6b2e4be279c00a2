// acs-sweep's command line (tools/README.md, "acs-sweep"): the controller and timing flags
// every tool shares, the samples, and the dispersion set, from flags or from a file whose
// keys are the dispersion flags' names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "acs/sim/dispersions.hpp"
#include "sweep_sample.hpp"

namespace acs::tools {

//! The dispersion flags as given (CLI11 binds to these).
struct DispersionFlags {
  double moment = 0.0;
  double product = 0.0;
  double axis_deg = 0.0;
  std::string attitude = "fixed";
  std::vector<double> initial_euler_deg{0.0, 0.0, 0.0};
  double rate_deg_s = 0.0;
  std::string rate = "shell";
  double com_offset_m = 0.0;
  double jet_thrust_scatter = 0.0;
  double jet_misalignment_deg = 0.0;
  double valve_delay_ms = 0.0;
  double min_impulse_scatter = 0.0;

  sim::Dispersions dispersions() const;
  //! What is inconsistent between the settings, or empty; `prefix` goes before each name
  //! ("--" for flags, "" for a file's keys).
  std::string error(const std::string& prefix) const;
};

//! --inertia-moment-scatter, --inertia-product-scatter, --inertia-axis-deg,
//! --initial-attitude, --initial-euler-deg, --initial-rate-deg-s, --initial-rate-distribution,
//! and the csm's kJetDispersionKeys; returns them, in the order added.
//! The dispersion keys of the csm vehicle's jets and centre of mass (the ideal one has none).
constexpr const char* kJetDispersionKeys[] = {"com-offset-m", "jet-thrust-scatter",
                                              "jet-misalignment-deg", "valve-delay-ms",
                                              "min-impulse-scatter"};

std::vector<CLI::Option*> addDispersionFlags(CLI::App& app, DispersionFlags& flags);

//! Reads a dispersion file (TOML or INI, key = value at the top level, the keys being the
//! dispersion flags without "--") into `flags`; "" or one line: "FILE: key: what is wrong".
//! `words` receives what the file set, as command-line words (--key value).
std::string readDispersionFile(const std::string& path, DispersionFlags& flags,
                               std::vector<std::string>& words);

struct SweepRequest {
  SweepPlan plan;
  unsigned jobs = 1;
  std::string out;                      //!< empty: nothing written
  std::optional<std::uint64_t> sample;  //!< --sample alone, as an index from 0
  std::string command;  //!< the command that gives this sweep.csv, each dispersion a flag

  //! What every rank must run alike: the command, and --sample.
  std::string planText() const;
};

//! Parses and checks the command line, and makes --out's folder when `root` (rank 0, which
//! alone speaks and writes); an exit code when the tool must stop (0 after --help, 2 on bad
//! input, with one line on stderr).
std::optional<int> parseSweep(int argc, char** argv, bool root, SweepRequest& request);

}  // namespace acs::tools
