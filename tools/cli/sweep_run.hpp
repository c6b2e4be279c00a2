// acs-sweep's run and report (tools/README.md, "acs-sweep"): every rank runs its share of
// the samples; rank 0 takes the records in index order from its own workers and the other
// ranks, writes sweep.csv under a temporary name and renames it when complete.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "acs/sim/summary.hpp"
#include "sweep_options.hpp"
#include "sweep_output.hpp"
#include "sweep_world.hpp"

namespace acs::tools {

struct SweepOutcome {
  int exit_code = 0;
  std::string error;       //!< one line for stderr when the run failed
  bool abort_all = false;  //!< a failure the other ranks do not know of
  SweepSummary summary{kMaxKinds};
  double elapsed_s = 0.0;
  std::vector<sim::SummaryRow> sample_rows;  //!< --sample: one per error kind
};

//! The whole sweep, or --sample's one sample (on rank 0); SIGINT and SIGTERM stop it with
//! nothing written.
SweepOutcome runSweep(const SweepRequest& request, const SweepWorld& world);

//! Rank 0 prints the summary (or the error); ends MPI; returns main's exit code.
int reportSweep(const SweepRequest& request, const SweepOutcome& outcome, SweepWorld& world);

}  // namespace acs::tools
