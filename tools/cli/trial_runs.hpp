// A list of trials through one link, as acs-trials (direct) and acs-plant (over the bus) both
// run it: each trial's CSV written whole or not at all, the summary rows of the completed
// trials, and one line saying why a list stopped early (a stop signal, a stalled link, a
// diverged plant, a file not written) with the exit code for it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "acs/sim/responses.hpp"
#include "acs/sim/summary.hpp"
#include "acs/sim/trial.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "stop.hpp"

namespace acs::tools {

struct TrialList {
  std::vector<sim::RunSpec> runs;
  sim::Timing timing;
  ControllerConfig controller;           //!< the label of the summary rows
  std::uint32_t first_run = 1;           //!< run numbers first_run, first_run + 1, …
  std::filesystem::path csv_dir;         //!< empty: no trial CSVs
  Euler321 platform_321{0.0, 0.0, 0.0};  //!< [rad] the CSM plant's IMU alignment
  sim::JetFailures failures;             //!< the CSM plant's failed jets
};

struct TrialListResult {
  std::vector<sim::SummaryRow> rows;  //!< the completed trials, in order
  int exit_code = exit_code::kOk;
  std::string error;  //!< why the list stopped early, empty when it did not
};

//! The summary rows as summary.csv, written whole or not at all; "" or the error line.
std::string writeSummary(const std::filesystem::path& file,
                         const std::vector<sim::SummaryRow>& rows);

//! The responses as responses.csv, written whole or not at all; "" or the error line.
std::string writeResponses(const std::filesystem::path& file,
                           const std::vector<sim::ResponseRow>& rows);

//! A completed run's responses: each named with the run and printed on stdout, one line each,
//! then moved from `run` to the end of `all`.
void reportResponses(const std::string& run_name, std::vector<sim::ResponseRow>& run,
                     std::vector<sim::ResponseRow>& all);
//! The same for the answers a bus link took, of a run of error kind `error`.
void reportResponses(const std::string& run_name, ErrorKind error,
                     const std::vector<CommandResponse>& run, std::vector<sim::ResponseRow>& all);

//! The report of a trial list: the summary table on stdout, or `tool: error (N runs
//! completed; no summary written)` on stderr; its exit code.
int reportTrialList(const char* tool, const TrialListResult& result);

//! Why one trial did not complete (`divergence`: the plant's words when it stopped the run),
//! and its exit code.
TrialListResult stoppedAt(const sim::RunSpec& spec, const sim::LoopOutcome& outcome,
                          const std::string& link_error, const std::string& divergence,
                          bool wrote_csv);

//! Runs the list with a plant vehicle of type Plant (sim::IdealPlant or sim::CsmPlant, built
//! afresh for each trial); probe(truth) sees every row (sim::runTrial); after each completed
//! trial calls done(spec, result).
template <class Plant, class Link, class Done, class Probe = sim::NoProbe>
TrialListResult runTrialList(Link& link, const TrialList& list, Done&& done, Probe&& probe = {}) {
  TrialListResult result;
  std::uint32_t run = list.first_run;
  for (const sim::RunSpec& spec : list.runs) {
    std::optional<OutputFile> csv;
    if (!list.csv_dir.empty()) {
      csv.emplace(list.csv_dir / (spec.name + ".csv"));
      if (!csv->ok()) {
        return TrialListResult{result.rows, exit_code::kFailure, csv->error()};
      }
    }
    StoppableLink<Link> stoppable(link);
    Plant plant = sim::trialPlant<Plant>(list.platform_321, list.failures);
    const sim::TrialResult r = sim::runTrial(stoppable, plant, run++, spec, list.timing,
                                             csv ? &csv->stream() : nullptr, probe);
    if (!r.outcome.completed) {
      TrialListResult stopped =
          stoppedAt(spec, r.outcome, link.error(),
                    r.outcome.diverged ? plant.divergence() : std::string(), csv.has_value());
      stopped.rows = result.rows;
      return stopped;
    }
    if (csv && !csv->commit()) {
      return TrialListResult{result.rows, exit_code::kFailure, csv->error()};
    }
    result.rows.push_back(sim::SummaryRow{spec.name, list.controller, spec.target_euler, r.metrics,
                                          list.timing, r.csm});
    done(spec, r);
  }
  return result;
}

}  // namespace acs::tools
