// acs-sweep: the closed loop of acs-trials over many targets on SO(3), on every core.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "acs/sim/direct_link.hpp"
#include "acs/sim/sampling.hpp"
#include "acs/sim/summary.hpp"
#include "acs/sim/trial.hpp"
#include "options.hpp"

namespace fs = std::filesystem;
using namespace acs;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kConvergedErrorDeg = 0.1;
constexpr double kAngleBinDeg = 30.0;
constexpr int kAngleBins = 6;
constexpr double kLockPitchDeg[] = {80.0, 85.0, 89.0};

// One component and its link per error kind per worker, so workers share nothing mutable.
struct KindLoop {
  explicit KindLoop(const ComponentConfig& config) { component.configure(config); }
  KindLoop(const KindLoop&) = delete;
  KindLoop& operator=(const KindLoop&) = delete;
  AttitudeControlComponent component;
  sim::DirectLink<AttitudeControlComponent> link{component};
};

struct TrialOutcome {
  bool completed = false;
  sim::Metrics metrics;
};

// What the workers share: the next job to take and how many are done. Job j is sample
// j / kinds with error kind j % kinds, so results land in (sample, error) order.
struct JobBoard {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex mutex;
  std::condition_variable all_done;
};

void runJobs(const std::vector<ComponentConfig>& configs,
             const std::vector<sim::SweepSample>& samples, const sim::Timing& timing,
             JobBoard& board, std::vector<TrialOutcome>& outcomes) {
  std::vector<std::unique_ptr<KindLoop>> loops;
  for (const ComponentConfig& c : configs) {
    loops.push_back(std::make_unique<KindLoop>(c));
  }
  const std::size_t total = outcomes.size();
  for (std::size_t job = board.next++; job < total; job = board.next++) {
    const std::size_t index = job / configs.size();
    const Quat& q_target = samples[index].q_target;
    const sim::RunSpec spec{"sample" + std::to_string(index + 1), toEuler321(q_target), q_target, {}};
    const sim::RigidBodyState initial{Quat::Identity(), samples[index].omega_0_B};
    // A fresh run number per trial resets the component, so no trial sees another's history.
    const sim::TrialResult r =
        sim::runTrial(loops[job % configs.size()]->link, static_cast<std::uint32_t>(index + 1),
                      spec, timing, nullptr, initial);
    outcomes[job] = TrialOutcome{r.outcome.completed, r.metrics};
    if (++board.done == total) {
      const std::lock_guard<std::mutex> lock(board.mutex);
      board.all_done.notify_all();
    }
  }
}

// A bar with rate and ETA redrawn in place on a terminal; a plain line every few seconds
// otherwise, so logs stay readable.
class Progress {
 public:
  explicit Progress(std::size_t total)
      : total_(total), tty_(isatty(STDERR_FILENO) == 1), start_(Clock::now()), last_(start_) {}

  void show(std::size_t done) {
    const Clock::time_point now = Clock::now();
    if (!tty_ && now - last_ < std::chrono::seconds(5)) {
      return;
    }
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    const double fraction = static_cast<double>(done) / static_cast<double>(total_);
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(fraction * kWidth);
      std::fprintf(stderr, "\r[%s%s] %3.0f%% %zu/%zu trials  %.0f trials/s  ETA %.0f s ",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(),
                   100.0 * fraction, done, total_, rate, eta);
    } else {
      std::fprintf(stderr, "acs-sweep: %zu/%zu trials, %.0f trials/s, ETA %.0f s\n", done, total_,
                   rate, eta);
    }
  }

  void finish() {
    if (tty_) {
      show(total_);
      std::fputc('\n', stderr);
    }
  }

 private:
  std::size_t total_;
  bool tty_;
  Clock::time_point start_;
  Clock::time_point last_;
};

std::vector<TrialOutcome> runSweep(const std::vector<ComponentConfig>& configs,
                                   const std::vector<sim::SweepSample>& samples,
                                   const sim::Timing& timing, unsigned jobs) {
  std::vector<TrialOutcome> outcomes(samples.size() * configs.size());
  JobBoard board;
  Progress progress(outcomes.size());
  std::vector<std::thread> workers;
  for (unsigned i = 0; i < jobs; ++i) {
    workers.emplace_back(runJobs, std::cref(configs), std::cref(samples), std::cref(timing),
                         std::ref(board), std::ref(outcomes));
  }
  {
    std::unique_lock<std::mutex> lock(board.mutex);
    while (!board.all_done.wait_for(lock, std::chrono::milliseconds(200),
                                    [&] { return board.done == outcomes.size(); })) {
      progress.show(board.done);
    }
  }
  for (std::thread& w : workers) {
    w.join();
  }
  progress.finish();
  return outcomes;
}

bool converged(const sim::Metrics& m) {
  return m.settle_s.has_value() && m.final_error_deg < kConvergedErrorDeg;
}

void writeSweepCsv(std::ostream& out, const std::vector<ComponentConfig>& configs,
                   const std::vector<sim::SweepSample>& samples,
                   const std::vector<TrialOutcome>& outcomes) {
  out << "sample,error,qdw,qdx,qdy,qdz,target_roll_deg,target_pitch_deg,target_yaw_deg,"
      << sim::metricsHeader() << ",converged\n";
  for (std::size_t job = 0; job < outcomes.size(); ++job) {
    const Quat& q = samples[job / configs.size()].q_target;
    const Euler321 e = toEuler321(q);
    const sim::Metrics& m = outcomes[job].metrics;
    out << job / configs.size() + 1 << ','
        << sim::name(configs[job % configs.size()].controller.error) << ',' << sim::exact(q.w())
        << ',' << sim::exact(q.x()) << ',' << sim::exact(q.y()) << ',' << sim::exact(q.z()) << ','
        << sim::exact(e.roll * kDegPerRad) << ',' << sim::exact(e.pitch * kDegPerRad) << ','
        << sim::exact(e.yaw * kDegPerRad) << ',' << sim::metricsCsv(m) << ','
        << (converged(m) ? 1 : 0) << '\n';
  }
}

// Convergence fraction per error kind over the samples a bin selects.
template <class InBin>
void printBin(const char* label, const std::vector<ComponentConfig>& configs,
              const std::vector<sim::SweepSample>& samples,
              const std::vector<TrialOutcome>& outcomes, InBin inBin) {
  std::vector<std::size_t> hits(configs.size(), 0);
  std::size_t count = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const sim::Metrics& first = outcomes[i * configs.size()].metrics;
    if (!inBin(first.initial_angle_deg, std::fabs(toEuler321(samples[i].q_target).pitch))) {
      continue;
    }
    ++count;
    for (std::size_t k = 0; k < configs.size(); ++k) {
      hits[k] += converged(outcomes[i * configs.size() + k].metrics) ? 1 : 0;
    }
  }
  std::printf("%-22s %8zu", label, count);
  for (std::size_t k = 0; k < configs.size(); ++k) {
    if (count == 0) {
      std::printf(" %9s", "-");
    } else {
      std::printf(" %9.4f", static_cast<double>(hits[k]) / static_cast<double>(count));
    }
  }
  std::printf("\n");
}

void printSummary(const std::vector<ComponentConfig>& configs,
                  const std::vector<sim::SweepSample>& samples,
                  const std::vector<TrialOutcome>& outcomes) {
  const ControllerConfig& c = configs.front().controller;
  std::printf(
      "convergence fraction (settled and final error < %.1f deg); fl %s, design inertia "
      "%s, gains %s\n",
      kConvergedErrorDeg, sim::onOff(c.feedback_linearization), sim::name(c.design_inertia),
      sim::name(c.gains));
  std::printf("%-22s %8s", "bin", "targets");
  for (const ComponentConfig& k : configs) {
    std::printf(" %9s", sim::name(k.controller.error));
  }
  std::printf("\n");
  printBin("all", configs, samples, outcomes, [](double, double) { return true; });
  for (int b = 0; b < kAngleBins; ++b) {
    const double low = b * kAngleBinDeg;
    const double high = low + kAngleBinDeg;
    char label[32];
    std::snprintf(label, sizeof label, "angle %.0f-%.0f deg", low, high);
    // The last bin is closed so that a half turn (180°) is counted.
    printBin(label, configs, samples, outcomes, [&](double angle_deg, double) {
      return angle_deg >= low && (angle_deg < high || b == kAngleBins - 1);
    });
  }
  for (double lock : kLockPitchDeg) {
    char label[32];
    std::snprintf(label, sizeof label, "|pitch| >= %.0f deg", lock);
    printBin(label, configs, samples, outcomes,
             [&](double, double pitch_rad) { return pitch_rad * kDegPerRad >= lock; });
  }
}

// Finite and in [low, high], with a message that says so.
CLI::Validator finiteIn(double low, double high) {
  return CLI::Validator(
      [low, high](std::string& v) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end != '\0' || !(x >= low && x <= high)) {
          return "'" + v + "' is not a number in [" + sim::exact(low) + ", " + sim::exact(high) +
                 "]";
        }
        return std::string();
      },
      "NUMBER");
}

// Decimal digits within 64 bits: CLI11 alone would wrap "-1" or 2⁶⁴ around.
CLI::Validator seedNumber() {
  return CLI::Validator(
      [](std::string& v) {
        errno = 0;
        const bool digits = !v.empty() && std::all_of(v.begin(), v.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || (std::strtoull(v.c_str(), nullptr, 10), errno == ERANGE)) {
          return "'" + v + "' is not an integer in [0, 2^64 - 1]";
        }
        return std::string();
      },
      "UINT64");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Sweeps the closed loop of acs-trials over many step targets on SO(3): uniform "
      "random (--samples, --seed) or a grid of rotation angle x pitch (--grid); both "
      "error kinds by default; every core."};
  app.name("acs-sweep");
  tools::ControllerFlags controller;
  tools::TrialFlags trial;
  tools::addControllerFlags(app, controller, true);
  tools::addTimingFlags(app, trial);  // the targets come from the sampler
  std::size_t sample_count = 1000;
  std::uint64_t seed = 1;
  double grid_step_deg = 5.0;
  double initial_rate_deg_s = 0.0;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  std::string out;
  CLI::Option* samplesOption =
      app.add_option("--samples", sample_count, "Random targets, uniform on SO(3)")
          ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
          ->capture_default_str();
  app.add_option("--seed", seed, "Seed of the portable generator (targets and initial rates)")
      ->check(seedNumber())
      ->capture_default_str();
  CLI::Option* gridOption =
      app.add_flag("--grid",
                   "Walk a grid of rotation angle (0-180 deg] x pitch [0, 90] deg "
                   "instead of random targets")
          ->excludes(samplesOption);
  app.add_option("--grid-step-deg", grid_step_deg, "Grid spacing; 90 must be a multiple of it")
      ->check(finiteIn(0.1, 90.0))
      ->needs(gridOption)
      ->capture_default_str();
  app.add_option("--initial-rate-deg-s", initial_rate_deg_s,
                 "Initial body rate magnitude, direction uniform from the seed [deg/s]")
      ->check(finiteIn(0.0, 500.0))
      ->capture_default_str();
  app.add_option("--jobs", jobs, "Worker threads (default: every core)")
      ->check(CLI::Range(1U, 1024U))
      ->capture_default_str();
  app.add_option("--out", out, "Write DIR/sweep.csv, one row per target and error kind");
  if (const auto rc = tools::parseCommandLine(app, argc, argv)) {
    return *rc;
  }
  if (const std::string e = trial.timingError(); !e.empty()) {
    return tools::usageError(app, e);
  }
  const double divisions = 90.0 / grid_step_deg;
  if (std::fabs(divisions - std::round(divisions)) > 1e-9 * divisions) {
    return tools::usageError(app, "--grid-step-deg " + sim::exact(grid_step_deg) +
                                      " does not divide 90 into a whole number of steps");
  }
  std::vector<ComponentConfig> configs;
  for (ErrorKind kind : controller.errorKinds()) {
    configs.push_back(controller.component(kind));
    if (AttitudeControlComponent().configure(configs.back()) != Status::Ok) {
      return tools::usageError(app, "the controller configuration was rejected");
    }
  }
  std::error_code ec;
  if (!out.empty() && (fs::create_directories(out, ec), ec)) {
    return tools::usageError(app, "--out " + out + ": cannot create the folder: " + ec.message());
  }

  const double rate_rad_s = initial_rate_deg_s * kRadPerDeg;
  const std::vector<sim::SweepSample> samples =
      gridOption->count() > 0
          ? sim::gridSamples(static_cast<int>(std::lround(divisions)), seed, rate_rad_s)
          : sim::randomSamples(sample_count, seed, rate_rad_s);
  const sim::Timing timing = trial.timing();
  const Clock::time_point start = Clock::now();
  const std::vector<TrialOutcome> outcomes = runSweep(configs, samples, timing, jobs);
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (std::any_of(outcomes.begin(), outcomes.end(),
                  [](const TrialOutcome& o) { return !o.completed; })) {
    std::cerr << "acs-sweep: a trial stopped early: the component did not answer a state\n";
    return 1;
  }

  if (!out.empty()) {
    const fs::path file = fs::path(out) / "sweep.csv";
    std::ofstream csv(file);
    writeSweepCsv(csv, configs, samples, outcomes);
    if (!csv) {
      std::cerr << "acs-sweep: cannot write " << file << '\n';
      return 1;
    }
  }
  printSummary(configs, samples, outcomes);
  std::printf(
      "%zu trials (%zu targets x %zu error kinds, %g s at %g Hz) in %.2f s with %u jobs: "
      "%.0f trials/s\n",
      outcomes.size(), samples.size(), configs.size(), timing.duration_s, timing.rate_hz, elapsed_s,
      jobs, static_cast<double>(outcomes.size()) / elapsed_s);
  return 0;
}
