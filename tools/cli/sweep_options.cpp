#include "sweep_options.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "acs/csm_vehicle.hpp"
#include "acs/sim/trial_csv.hpp"
#include "acs/so3.hpp"
#include "options.hpp"
#include "output.hpp"

namespace fs = std::filesystem;

namespace acs::tools {

namespace {

constexpr const char* kDispersionGroup =
    "Dispersions (the plant's truth; the keys of a --dispersions file)";

// Decimal digits within 64 bits: CLI11 alone would wrap "-1" or 2⁶⁴ around.
CLI::Validator unsignedNumber(const std::string& range) {
  return CLI::Validator(
      [range](std::string& v) {
        errno = 0;
        const bool digits = !v.empty() && std::all_of(v.begin(), v.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || (std::strtoull(v.c_str(), nullptr, 10), errno == ERANGE)) {
          return "'" + v + "' is not an integer in " + range;
        }
        return std::string();
      },
      "UINT64");
}

// A word as a POSIX shell reads it back.
std::string shellQuoted(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
           std::strchr("_-+.,:/=", c) != nullptr;
  });
  if (plain) {
    return word;
  }
  std::string quoted = "'";
  for (char c : word) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

// The given options as command-line words: --name, then the values joined by commas.
template <class Options>
void appendWords(const Options& options, std::vector<std::string>& words) {
  for (const CLI::Option* o : options) {
    if (o->count() == 0) {
      continue;
    }
    words.push_back(o->get_name());
    if (o->get_expected_max() == 0) {
      continue;  // a flag
    }
    std::string joined;
    for (const std::string& r : o->results()) {
      joined += (joined.empty() ? "" : ",") + r;
    }
    words.push_back(joined);
  }
}

// CLI11 names an option --name; in a file the key is the name alone.
std::string asKey(const std::string& message) {
  return message.rfind("--", 0) == 0 ? message.substr(2) : message;
}

// Top-level keys only, each a dispersion flag: CLI11 reads a section as a subcommand and would
// silently skip one, so sections and unknown keys are told here, before the values are read.
std::string checkKeys(std::istream& in, const std::vector<CLI::Option*>& options) {
  std::string allowed;
  for (const CLI::Option* o : options) {
    allowed += (allowed.empty() ? "" : ", ") + o->get_name().substr(2);
  }
  // CLI11 takes a line without '=' as a flag's name, and its dots as sections: tell it here.
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start != std::string::npos && std::strchr("#;[", line[start]) == nullptr &&
        line.find('=') == std::string::npos) {
      return "line " + std::to_string(number) + ": '" + line.substr(start) +
             "' is not key = value; the keys are " + allowed;
    }
  }
  in.clear();
  in.seekg(0);
  for (const CLI::ConfigItem& item : CLI::ConfigBase().from_config(in)) {
    if (!item.parents.empty()) {
      return "section [" + item.parents.front() + "]: sections are not used; the keys are " +
             allowed + ", at the top level";
    }
    const bool known = std::any_of(options.begin(), options.end(), [&](const CLI::Option* o) {
      return o->get_name() == "--" + item.name;
    });
    if (!known) {
      return "'" + item.name + "' is not a dispersion key; the keys are " + allowed;
    }
  }
  return {};
}

// A positive count from the environment, or 0 when absent or not a count.
unsigned environmentCount(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr) {
    return 0;
  }
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && n > 0 && n <= 1024 ? static_cast<unsigned>(n) : 0;
}

unsigned defaultJobs() {
  // Under Slurm a task gets its CPUs; under mpirun the ranks of a node share its cores.
  if (const unsigned cpus = environmentCount("SLURM_CPUS_PER_TASK"); cpus > 0) {
    return cpus;
  }
  const unsigned local_ranks = std::max(1U, environmentCount("OMPI_COMM_WORLD_LOCAL_SIZE"));
  return std::max(1U, std::thread::hardware_concurrency() / local_ranks);
}

// Output on the standard streams from rank 0 only: the others parse the same line in silence.
class Silence {
 public:
  explicit Silence(bool on)
      : out_(on ? std::cout.rdbuf(nullptr) : nullptr),
        err_(on ? std::cerr.rdbuf(nullptr) : nullptr),
        on_(on) {}
  ~Silence() {
    if (on_) {
      std::cout.rdbuf(out_);
      std::cerr.rdbuf(err_);
      std::cout.clear();
      std::cerr.clear();
    }
  }
  Silence(const Silence&) = delete;
  Silence& operator=(const Silence&) = delete;

 private:
  std::streambuf* out_;
  std::streambuf* err_;
  bool on_;
};

}  // namespace

sim::Dispersions DispersionFlags::dispersions() const {
  sim::Dispersions d;
  d.inertia.moment = moment;
  d.inertia.product = product;
  d.inertia.axis_rad = axis_deg * kRadPerDeg;
  d.attitude = attitude == "uniform" ? sim::AttitudeDraw::Uniform : sim::AttitudeDraw::Fixed;
  d.q_NB_0 =
      fromEuler321(Euler321{initial_euler_deg[0] * kRadPerDeg, initial_euler_deg[1] * kRadPerDeg,
                            initial_euler_deg[2] * kRadPerDeg});
  d.rate = rate == "ball" ? sim::RateDraw::Ball : sim::RateDraw::Shell;
  d.rate_rad_s = rate_deg_s * kRadPerDeg;
  d.jets.com_offset_m = com_offset_m;
  d.jets.thrust = jet_thrust_scatter;
  d.jets.misalignment_rad = jet_misalignment_deg * kRadPerDeg;
  d.jets.valve_delay_max_s = valve_delay_ms * 1e-3;
  d.jets.min_impulse = min_impulse_scatter;
  return d;
}

std::string DispersionFlags::error(const std::string& prefix) const {
  const bool turned = std::any_of(initial_euler_deg.begin(), initial_euler_deg.end(),
                                  [](double a) { return a != 0.0; });
  if (attitude == "uniform" && turned) {
    return prefix + "initial-euler-deg is the fixed initial attitude; it cannot go with " + prefix +
           "initial-attitude uniform";
  }
  return {};
}

std::vector<CLI::Option*> addDispersionFlags(CLI::App& app, DispersionFlags& f) {
  std::vector<CLI::Option*> options{
      app.add_option("--inertia-moment-scatter", f.moment,
                     "Relative 1-sigma of each moment of inertia (diagonal entry), e.g. 0.05")
          ->check(tools::numberIn(0.0, 0.3, true)),
      app.add_option("--inertia-product-scatter", f.product,
                     "Relative 1-sigma of each product of inertia (off-diagonal pair)")
          ->check(tools::numberIn(0.0, 1.0, true)),
      app.add_option("--inertia-axis-deg", f.axis_deg,
                     "1-sigma of each component of the principal axes' misalignment [deg]")
          ->check(tools::numberIn(0.0, 10.0, true)),
      app.add_option("--initial-attitude", f.attitude,
                     "fixed (at --initial-euler-deg) or uniform on SO(3)")
          ->check(oneOf({"fixed", "uniform"})),
      app.add_option("--initial-euler-deg", f.initial_euler_deg,
                     "The fixed initial attitude R,P,Y (3-2-1) [deg]")
          ->delimiter(',')
          ->expected(3)
          ->check(tools::numberIn(-360.0, 360.0, true)),
      app.add_option("--initial-rate-deg-s", f.rate_deg_s,
                     "Initial body rate magnitude (shell) or bound (ball), direction uniform "
                     "from the seed [deg/s]")
          ->check(tools::numberIn(0.0, 500.0, true)),
      app.add_option("--initial-rate-distribution", f.rate,
                     "shell: |w| exactly the magnitude; ball: uniform in the ball |w| <= it")
          ->check(oneOf({"shell", "ball"})),
      app.add_option("--com-offset-m", f.com_offset_m,
                     "csm: 1-sigma of each component of the centre of mass offset (the jets' "
                     "moment arms r - c) [m]")
          ->check(tools::numberIn(0.0, 0.5, true)),
      app.add_option("--jet-thrust-scatter", f.jet_thrust_scatter,
                     "csm: relative 1-sigma of each jet's thrust (its propellant follows)")
          ->check(tools::numberIn(0.0, 0.2, true)),
      app.add_option("--jet-misalignment-deg", f.jet_misalignment_deg,
                     "csm: 1-sigma of each component of each jet's direction misalignment [deg]")
          ->check(tools::numberIn(0.0, 10.0, true)),
      app.add_option("--valve-delay-ms", f.valve_delay_ms,
                     "csm: each jet's valve delay uniform in [0, this] [ms]")
          ->check(tools::numberIn(0.0, 50.0, true)),
      app.add_option("--min-impulse-scatter", f.min_impulse_scatter,
                     "csm: relative 1-sigma of the 14 ms minimum impulse: each jet's on-time "
                     "error, added to its every pulse")
          ->check(tools::numberIn(0.0, 1.0, true))};
  for (CLI::Option* o : options) {
    o->group(kDispersionGroup)->capture_default_str();
  }
  return options;
}

std::string readDispersionFile(const std::string& path, DispersionFlags& flags,
                               std::vector<std::string>& words) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    return path + ": not a readable file";
  }
  std::ifstream in(path);
  if (!in) {
    return path + ": cannot read: " + std::strerror(errno);
  }
  CLI::App keys{"dispersion keys"};
  keys.allow_config_extras(CLI::config_extras_mode::error);
  const std::vector<CLI::Option*> options = addDispersionFlags(keys, flags);
  if (const std::string e = checkKeys(in, options); !e.empty()) {
    return path + ": " + e;
  }
  in.clear();
  in.seekg(0);
  try {
    keys.parse_from_stream(in);
  } catch (const CLI::ParseError& e) {
    return path + ": " + asKey(e.what());
  }
  if (const std::string e = flags.error(""); !e.empty()) {
    return path + ": " + e;
  }
  appendWords(options, words);
  return {};
}

namespace {

// Everything the command line binds, and the options the checks after parsing look at.
struct SweepFlags {
  ControllerFlags controller;
  TrialFlags trial;
  DispersionFlags dispersion;
  std::uint64_t sample_count = 1000;
  std::uint64_t sample = 0;
  double grid_step_deg = 5.0;
  std::string dispersion_file;
  CLI::Option* grid = nullptr;
  CLI::Option* sampleOption = nullptr;
  CLI::Option* file = nullptr;
  CLI::Option* duration = nullptr;
  std::vector<CLI::Option*> dispersions;
  double fail_off_prob = 0.0;
  double fail_on_prob = 0.0;
  std::string platform = "N";
};

void addSweepFlags(CLI::App& app, SweepFlags& f, SweepRequest& request) {
  addVehicleFlags(app, f.controller);
  addControllerFlags(app, f.controller, true);
  f.duration = addTimingFlags(app, f.trial);  // the targets come from the sampler
  addFailureFlags(app, f.trial);
  app.add_option("--fail-off-prob", f.fail_off_prob,
                 "csm: each sample fails one jet off with this probability, the jet and the "
                 "time (in its slew) drawn from the sample's own stream")
      ->check(tools::numberIn(0.0, 1.0, true))
      ->excludes("--fail-off");
  app.add_option("--fail-on-prob", f.fail_on_prob,
                 "csm: each sample fails one jet on with this probability, drawn likewise")
      ->check(tools::numberIn(0.0, 1.0, true))
      ->excludes("--fail-on");
  app.add_option("--platform", f.platform,
                 "csm: N, the platform at --platform-euler-deg (default 0,0,0: P = N) for "
                 "every sample; auto, each sample's alignment from the FSW's planner (the "
                 "smallest max |MGA| along its slew)")
      ->check(oneOf({"N", "auto"}))
      ->capture_default_str();
  CLI::Option* samples =
      app.add_option("--samples", f.sample_count, "Random targets, uniform on SO(3)")
          ->check(tools::wholeNumberIn(1, 100000000))
          ->capture_default_str();
  app.add_option("--seed", request.plan.design.seed,
                 "Seed of the portable generator (every draw of every sample)")
      ->check(unsignedNumber("[0, 2^64 - 1]"))
      ->capture_default_str();
  f.grid = app.add_flag("--grid",
                        "Walk a grid of rotation angle (0-180 deg] x pitch [0, 90] deg "
                        "instead of random targets")
               ->excludes(samples);
  app.add_option("--grid-step-deg", f.grid_step_deg, "Grid spacing; 90 must be a multiple of it")
      ->check(tools::numberIn(0.1, 90.0, true))
      ->needs(f.grid)
      ->capture_default_str();
  f.dispersions = addDispersionFlags(app, f.dispersion);
  f.file = app.add_option("--dispersions", f.dispersion_file,
                          "Read the dispersion set from FILE (TOML or INI: key = value, the keys "
                          "being the dispersion flags without --) instead of flags")
               ->check(tools::nonEmptyPath())
               ->type_name("FILE");
  for (CLI::Option* o : f.dispersions) {
    f.file->excludes(o);
  }
  f.sampleOption = app.add_option("--sample", f.sample,
                                  "Run sample N alone (sweep.csv's `sample`): its trial CSVs, "
                                  "sweep rows and summary.csv under --out")
                       ->check(unsignedNumber("[1, 2^64 - 1]"));
  app.add_option("--jobs", request.jobs, "Worker threads per rank (default: the rank's cores)")
      ->check(tools::wholeNumberIn(1, 1024))
      ->capture_default_str();
  app.add_option("--out", request.out,
                 "Write DIR/sweep.csv (one row per sample and error kind) and DIR/command.txt")
      ->check(tools::nonEmptyPath());
}

// The command that gives the same sweep.csv: what was given, the file's keys as flags, and
// neither where the output goes nor how many threads make it.
std::vector<std::string> commandWords(const CLI::App& app, const SweepFlags& f) {
  std::vector<std::string> words{"build/bin/acs-sweep"};
  appendWords(app.get_options([&](const CLI::Option* o) {
    return o != f.file && o != f.sampleOption && o->get_name() != "--out" &&
           o->get_name() != "--jobs" && o->get_name() != "--help";
  }),
              words);
  return words;
}

// What --vehicle csm cannot take: its window is per sample; "" when nothing of that was given.
std::string csmRefusal(const SweepFlags& f) {
  if (f.duration->count() > 0) {
    return "--duration does not apply to --vehicle csm: each sample's window is its slew "
           "(angle / rate + rate / acceleration) plus " +
           human(kCsmSettleS) + " s";
  }
  return {};
}

// The csm's slews start at the identity (its window is the slew from there): no initial
// attitude other than the identity, from flags or the file; "" when none was set.
std::string csmAttitudeRefusal(const DispersionFlags& d, const std::string& prefix) {
  if (d.attitude != "fixed" || d.initial_euler_deg != std::vector<double>{0.0, 0.0, 0.0}) {
    return prefix + "initial-attitude and " + prefix +
           "initial-euler-deg do not apply to --vehicle csm: its slews start at the identity "
           "(the inertia and the initial rate may be dispersed)";
  }
  return {};
}

// The ideal vehicle has no jets: none of their dispersions, from flags or the file (`words`
// holds both); "" when none was set.
std::string jetRefusal(const std::vector<std::string>& words, const std::string& prefix) {
  for (const char* key : kJetDispersionKeys) {
    if (std::find(words.begin(), words.end(), std::string("--") + key) != words.end()) {
      return prefix + key +
             " needs --vehicle csm: the ideal vehicle has no jets (it takes the inertia-* and "
             "initial-* dispersions)";
    }
  }
  return {};
}

// The component configuration a vehicle's component accepts.
bool accepted(const ComponentConfig& c, bool csm) {
  return csm ? CsmDapComponent().configure(c) == Status::Ok
             : AttitudeControlComponent().configure(c) == Status::Ok;
}

// The checks CLI11 cannot make, the dispersion file, and the command; "" when all is well.
std::string checkSweep(const CLI::App& app, SweepFlags& f, SweepRequest& request) {
  const bool csm = f.controller.vehicle == VehicleChoice::Csm;
  if (std::string e = csm ? csmRefusal(f) : std::string(); !e.empty()) {
    return e;
  }
  if (std::string e = applyVehicle(app, f.controller, &f.trial); !e.empty()) {
    return e;
  }
  const bool platform_auto = f.platform == "auto";
  if (platform_auto && app.count("--platform-euler-deg") > 0) {
    return "--platform auto excludes --platform-euler-deg: the planner aligns each sample's "
           "platform";
  }
  for (const char* flag : {"--fail-off-prob", "--fail-on-prob", "--platform"}) {
    if (!csm && app.count(flag) > 0) {
      return std::string(flag) + " needs --vehicle csm";
    }
  }
  if (std::string e = f.trial.timingError(); !e.empty()) {
    return e;
  }
  const double divisions = 90.0 / f.grid_step_deg;
  if (std::fabs(divisions - std::round(divisions)) > 1e-9 * divisions) {
    return "--grid-step-deg " + sim::exact(f.grid_step_deg) +
           " does not divide 90 into a whole number of steps";
  }
  std::vector<std::string> words = commandWords(app, f);
  if (!f.dispersion_file.empty()) {
    if (const std::string e = readDispersionFile(f.dispersion_file, f.dispersion, words);
        !e.empty()) {
      return "--dispersions " + e;
    }
  } else if (std::string e = f.dispersion.error("--"); !e.empty()) {
    return e;
  }
  const std::string prefix = f.dispersion_file.empty() ? "--" : "--dispersions: ";
  if (std::string e = csm ? csmAttitudeRefusal(f.dispersion, prefix) : jetRefusal(words, prefix);
      !e.empty()) {
    return e;
  }
  for (const std::string& w : words) {
    request.command += (request.command.empty() ? "" : " ") + shellQuoted(w);
  }
  SweepPlan& plan = request.plan;
  for (ErrorKind kind : f.controller.errorKinds()) {
    plan.configs.push_back(f.controller.component(kind));
    if (!accepted(plan.configs.back(), csm)) {
      return "the controller configuration was rejected";
    }
  }
  plan.timing = f.trial.timing();
  plan.csm = csm;
  plan.platform_321 = f.controller.platform_321;
  plan.platform_auto = platform_auto;
  plan.failures = sim::FailureDesign{f.trial.failures, f.fail_off_prob, f.fail_on_prob};
  plan.design.grid_divisions = f.grid->count() > 0 ? static_cast<int>(std::lround(divisions)) : 0;
  plan.design.random_count = f.sample_count;
  plan.design.dispersions = f.dispersion.dispersions();
  if (f.sampleOption->count() > 0) {
    if (f.sample < 1 || f.sample > plan.design.count()) {
      return "--sample " + std::to_string(f.sample) + " is not a sample of this sweep (1 to " +
             std::to_string(plan.design.count()) + ")";
    }
    request.sample = f.sample - 1;
  }
  return {};
}

}  // namespace

std::string SweepRequest::planText() const {
  return sample ? command + " --sample " + std::to_string(*sample + 1) : command;
}

std::optional<int> parseSweep(int argc, char** argv, bool root, SweepRequest& request) {
  const Silence silence(!root);
  CLI::App app{
      "Sweeps the closed loop of acs-trials over many step targets on SO(3): uniform "
      "random (--samples, --seed) or a grid of rotation angle x pitch (--grid); both "
      "error kinds by default; the plant's inertia, initial attitude and rate (and the csm's "
      "jets and centre of mass) dispersed as asked; every core, and every rank under mpirun or "
      "srun. --vehicle csm flies each "
      "target as the csm slew of acs-trials --vehicle csm, in a window of its own."};
  app.name("acs-sweep");
  SweepFlags flags;
  request.jobs = defaultJobs();
  addSweepFlags(app, flags, request);
  if (const auto rc = parseCommandLine(app, argc, argv)) {
    return rc;
  }
  if (const std::string e = checkSweep(app, flags, request); !e.empty()) {
    return usageError(app, e);
  }
  std::error_code ec;
  if (root && !request.out.empty() && (fs::create_directories(request.out, ec), ec)) {
    return usageError(app, "--out " + request.out + ": cannot create the folder: " + ec.message());
  }
  return std::nullopt;
}

}  // namespace acs::tools
