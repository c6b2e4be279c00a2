#include "trial_runs.hpp"

#include <iostream>

#include "options.hpp"

namespace acs::tools {

std::string writeSummary(const std::filesystem::path& file,
                         const std::vector<sim::SummaryRow>& rows) {
  return writeFile(file, [&](std::ostream& out) { sim::writeSummaryCsv(out, rows); });
}

std::string writeResponses(const std::filesystem::path& file,
                           const std::vector<sim::ResponseRow>& rows) {
  return writeFile(file, [&](std::ostream& out) { sim::writeResponsesCsv(out, rows); });
}

void reportResponses(const std::string& run_name, std::vector<sim::ResponseRow>& run,
                     std::vector<sim::ResponseRow>& all) {
  for (sim::ResponseRow& row : run) {
    row.run = run_name;
    std::cout << sim::responseLine(row) << '\n';
    all.push_back(std::move(row));
  }
  run.clear();
}

void reportResponses(const std::string& run_name, ErrorKind error,
                     const std::vector<CommandResponse>& run, std::vector<sim::ResponseRow>& all) {
  std::vector<sim::ResponseRow> rows;
  for (const CommandResponse& r : run) {
    rows.push_back({{}, error, r, false});
  }
  reportResponses(run_name, rows, all);
}

TrialListResult stoppedAt(const sim::RunSpec& spec, const sim::LoopOutcome& outcome,
                          const std::string& link_error, const std::string& divergence,
                          bool wrote_csv) {
  TrialListResult r;
  const std::string at = " at step " + std::to_string(outcome.steps);
  const std::string unwritten = wrote_csv ? "; " + spec.name + ".csv not written" : "";
  if (stopSignal() != 0) {
    r.exit_code = exit_code::kSignalBase + stopSignal();
    r.error = "run " + spec.name + " interrupted by " + signalName(stopSignal()) + at + unwritten;
  } else if (outcome.diverged) {
    r.exit_code = exit_code::kDiverged;
    r.error = "run " + spec.name + at + ": " + divergence + unwritten;
  } else {
    r.exit_code = exit_code::kStalled;
    r.error = "run " + spec.name + " stalled" + at + ": " + link_error + unwritten;
  }
  return r;
}

int reportTrialList(const char* tool, const TrialListResult& result) {
  if (!result.error.empty()) {
    std::cerr << tool << ": " << result.error << " (" << result.rows.size()
              << " runs completed; no summary written)\n";
    return result.exit_code;
  }
  sim::printSummaryTable(std::cout, result.rows);
  return exit_code::kOk;
}

}  // namespace acs::tools
