#include "sweep_run.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "acs/sim/trial_csv.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "sweep_workers.hpp"

namespace fs = std::filesystem;

namespace acs::tools {

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_signal = 0;
void onSignal(int signal) { g_signal = signal; }

SweepOutcome failure(int code, std::string message, bool abort_all = false) {
  SweepOutcome o;
  o.exit_code = code;
  o.error = std::move(message);
  o.abort_all = abort_all;
  return o;
}

// "samples A-B" of chunk c, and "of rank R" when distributed.
std::string chunkName(const Partition& part, std::uint64_t c, bool distributed) {
  const std::uint64_t first = c * part.chunk + 1;
  return "samples " + std::to_string(first) + "-" + std::to_string(first + part.chunkSize(c) - 1) +
         (distributed ? " of rank " + std::to_string(part.owner(c)) : std::string());
}

// A transfer of chunk c that did not complete: a signal ended the run, or MPI failed (the
// other rank died). Either way the whole job ends (MPI_Abort, when there are ranks): the
// others may not know, and a transfer left pending must not be waited for.
SweepOutcome interrupted(const Transfer& t, const Partition& part, std::uint64_t c,
                         bool distributed) {
  const std::string where = chunkName(part, c, distributed);
  if (!t.error.empty()) {
    return failure(exit_code::kFailure,
                   "MPI failed at " + where + " (" + t.error + "); no sweep.csv written",
                   part.ranks > 1);
  }
  return failure(
      exit_code::kSignalBase + g_signal,
      "stopped by signal " + std::to_string(g_signal) + " at " + where + "; no sweep.csv written",
      part.ranks > 1);
}

std::string describe(const SampleRecord& r, const SweepPlan& plan) {
  const std::string sample = "sample " + std::to_string(r.index + 1);
  if (r.failure == SampleFailure::NoPhysicalInertia) {
    return sample + ": no physical inertia tensor in " + std::to_string(sim::kMaxInertiaDraws) +
           " draws";
  }
  const std::string kind =
      sample + " (" + sim::name(plan.configs[r.failed_kind].controller.error) + "): ";
  if (r.failure == SampleFailure::Diverged) {
    return kind + "the csm plant refused a jet command at step " + std::to_string(r.failed_step) +
           " (--sample " + std::to_string(r.index + 1) + " names the jet)";
  }
  return kind + "the component did not answer the state of step " + std::to_string(r.failed_step);
}

// The records of chunk c, one of this rank's, from its workers.
Transfer fetchOwn(std::uint64_t c, const Partition& part, LocalRunner& runner,
                  std::vector<SampleRecord>& records, const Poll& poll) {
  records.resize(part.chunkSize(c));
  for (SampleRecord& r : records) {
    while (!runner.next(r, std::chrono::milliseconds(200))) {
      if (!poll()) {
        return Transfer{};
      }
    }
  }
  return Transfer{poll(), {}};
}

// Where rank 0 puts the records: sweep.csv, through a temporary file, and the summary.
class RecordSink {
 public:
  explicit RecordSink(const SweepRequest& request)
      : request_(request), summary_(request.plan.configs.size()) {
    if (!request.out.empty()) {
      file_.emplace(fs::path(request.out) / "sweep.csv");
      csv_.emplace(file_->stream(), request.plan);
    }
  }

  std::string error() const { return file_ ? file_->error() : std::string(); }

  void add(const SampleRecord& r) {
    if (csv_) {
      csv_->rows(r);
    }
    summary_.add(r);
  }

  //! command.txt, then sweep.csv renamed into place: its name appears only when all is there.
  std::string commit() {
    if (!file_) {
      return {};
    }
    std::string e = writeFile(fs::path(request_.out) / "command.txt",
                              [&](std::ostream& out) { out << request_.command << '\n'; });
    return !e.empty() || file_->commit() ? e : file_->error();
  }

  const SweepSummary& summary() const { return summary_; }

 private:
  const SweepRequest& request_;
  std::optional<OutputFile> file_;
  std::optional<SweepCsv> csv_;
  SweepSummary summary_;
};

// A failed sample, named with its rank when there are ranks.
SweepOutcome failed(const SampleRecord& r, int rank, const SweepWorld& world,
                    const SweepPlan& plan) {
  const std::string where = world.distributed() ? "rank " + std::to_string(rank) + ", " : "";
  return failure(exit_code::kFailure, where + describe(r, plan), world.ranks() > 1);
}

// Rank 0: every chunk in order, each record checked, written and counted.
SweepOutcome gather(const SweepRequest& request, const SweepWorld& world, const Partition& part,
                    LocalRunner& runner) {
  std::optional<ChunkInbox> inbox;
  if (part.ranks > 1) {
    inbox.emplace(part);
  }
  RecordSink sink(request);  // after the inbox: on any early return the partial file goes first
  if (!sink.error().empty()) {
    return failure(exit_code::kFailure, sink.error());
  }
  const std::uint64_t kinds = request.plan.configs.size();
  Progress progress(part.total * kinds);
  const Poll poll = [&] {
    progress.show(sink.summary().samples() * kinds);
    return g_signal == 0;
  };
  std::vector<SampleRecord> records;
  for (std::uint64_t c = 0; c < part.chunks(); ++c) {
    const Transfer t = part.owner(c) == 0 ? fetchOwn(c, part, runner, records, poll)
                                          : inbox->take(c, records, poll);
    if (!t.done) {
      return interrupted(t, part, c, world.distributed());
    }
    for (const SampleRecord& r : records) {
      if (r.failure != SampleFailure::None) {
        return failed(r, part.owner(c), world, request.plan);
      }
      sink.add(r);
    }
  }
  progress.finish();
  if (std::string e = sink.commit(); !e.empty()) {
    return failure(exit_code::kFailure, std::move(e));
  }
  SweepOutcome outcome;
  outcome.summary = sink.summary();
  return outcome;
}

// Ranks above 0: their chunks in order to rank 0, which tells any failure.
SweepOutcome contribute(const SweepWorld& world, const Partition& part, LocalRunner& runner) {
  const Poll poll = [] { return g_signal == 0; };
  std::vector<SampleRecord> records;
  const auto n = static_cast<std::uint64_t>(part.ranks);
  for (std::uint64_t c = static_cast<std::uint64_t>(part.rank); c < part.chunks(); c += n) {
    Transfer t = fetchOwn(c, part, runner, records, poll);
    if (t.done) {
      t = world.send(records, poll);
    }
    if (!t.done) {
      return interrupted(t, part, c, true);
    }
    for (const SampleRecord& r : records) {
      if (r.failure != SampleFailure::None) {
        return failure(exit_code::kFailure, "");  // rank 0 reports it and ends the run
      }
    }
  }
  return {};
}

// --sample's trial CSVs, DIR/<error>/sample<N>.csv, opened under temporary names.
std::string openTrials(const SweepRequest& request, const std::string& run,
                       std::vector<std::unique_ptr<OutputFile>>& files,
                       std::array<std::ostream*, kMaxKinds>& streams) {
  const std::vector<ComponentConfig>& configs = request.plan.configs;
  for (std::size_t k = 0; k < configs.size() && !request.out.empty(); ++k) {
    const fs::path dir = fs::path(request.out) / sim::name(configs[k].controller.error);
    if (std::string e = makeOutputDir(dir); !e.empty()) {
      return e;
    }
    files.push_back(std::make_unique<OutputFile>(dir / (run + ".csv")));
    streams[k] = &files.back()->stream();
  }
  return {};
}

// The trial CSVs, then summary.csv, then the sample's sweep.csv rows; "" or the first error.
std::string commitSample(const SweepRequest& request, const SampleRecord& r,
                         const std::vector<sim::SummaryRow>& rows,
                         const std::vector<std::unique_ptr<OutputFile>>& trials) {
  for (const std::unique_ptr<OutputFile>& t : trials) {
    if (!t->commit()) {
      return t->error();
    }
  }
  const fs::path dir(request.out);
  std::string e =
      writeFile(dir / "summary.csv", [&](std::ostream& out) { sim::writeSummaryCsv(out, rows); });
  if (e.empty()) {
    e = writeFile(dir / "sweep.csv",
                  [&](std::ostream& out) { SweepCsv(out, request.plan).rows(r); });
  }
  return e;
}

// --sample: the sample's trial CSVs, its sweep rows and a summary.csv that tools/plot reads.
SweepOutcome runOne(const SweepRequest& request) {
  const SweepPlan& plan = request.plan;
  const std::uint64_t index = *request.sample;
  const std::string run = "sample" + std::to_string(index + 1);
  std::vector<std::unique_ptr<OutputFile>> trials;
  std::array<std::ostream*, kMaxKinds> streams{};
  if (std::string e = openTrials(request, run, trials, streams); !e.empty()) {
    return failure(exit_code::kFailure, std::move(e));
  }
  const SampleRecord r = SampleRunner(plan).run(index, streams);
  if (r.failure != SampleFailure::None) {
    return failure(exit_code::kFailure, describe(r, plan));
  }
  SweepOutcome outcome;
  for (std::size_t k = 0; k < plan.configs.size(); ++k) {
    outcome.sample_rows.push_back(
        sim::SummaryRow{run, plan.configs[k].controller, toEuler321(targetOf(r)), r.metrics[k],
                        windowOf(plan, targetOf(r)),
                        plan.csm ? std::optional<sim::CsmMetrics>(r.csm[k]) : std::nullopt});
  }
  if (request.out.empty()) {
    return outcome;
  }
  std::string e = commitSample(request, r, outcome.sample_rows, trials);
  return e.empty() ? outcome : failure(exit_code::kFailure, std::move(e));
}

}  // namespace

SweepOutcome runSweep(const SweepRequest& request, const SweepWorld& world) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  if (request.sample) {
    return world.root() ? runOne(request) : SweepOutcome{};
  }
  const Clock::time_point start = Clock::now();
  const std::uint64_t total = request.plan.design.count();
  const Partition part{total, Partition::chunkFor(total, world.ranks()), world.rank(),
                       world.ranks()};
  LocalRunner runner(request.plan, part, request.jobs);
  SweepOutcome outcome =
      world.root() ? gather(request, world, part, runner) : contribute(world, part, runner);
  outcome.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  return outcome;
}

int reportSweep(const SweepRequest& request, const SweepOutcome& outcome, SweepWorld& world) {
  if (!outcome.error.empty()) {
    std::cerr << "acs-sweep: " << outcome.error << '\n';
  }
  if (outcome.abort_all) {
    world.abort(outcome.exit_code);
  }
  if (!world.root() || outcome.exit_code != 0) {
    return world.finish(outcome.exit_code);
  }
  const SweepPlan& plan = request.plan;
  if (request.sample) {
    sim::printSummaryTable(std::cout, outcome.sample_rows);
    return world.finish(exit_code::kOk);
  }
  outcome.summary.print(stdout, plan.configs, plan.design.dispersions.inertia.any());
  const std::uint64_t trials = outcome.summary.samples() * plan.configs.size();
  const std::string jobs =
      (world.distributed() ? std::to_string(world.ranks()) + " ranks x " : std::string()) +
      std::to_string(request.jobs) + " jobs";
  char window[96];
  if (plan.csm) {
    std::snprintf(window, sizeof window, "csm, each its slew + %g s at %g Hz", kCsmSettleS,
                  plan.timing.rate_hz);
  } else {
    std::snprintf(window, sizeof window, "%g s at %g Hz", plan.timing.duration_s,
                  plan.timing.rate_hz);
  }
  std::printf("%llu trials (%llu targets x %zu error kinds, %s) in %.2f s with %s: %.0f trials/s\n",
              static_cast<unsigned long long>(trials),
              static_cast<unsigned long long>(outcome.summary.samples()), plan.configs.size(),
              window, outcome.elapsed_s, jobs.c_str(),
              static_cast<double>(trials) / outcome.elapsed_s);
  return world.finish(exit_code::kOk);
}

}  // namespace acs::tools
