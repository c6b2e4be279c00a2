#include "options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>

#include "acs/csm_gains.hpp"
#include "acs/dictionary_flight.hpp"
#include "acs/rcs.hpp"
#include "exit_codes.hpp"

namespace acs::tools {

namespace {

// Three comma-separated decimal numbers, e.g. "-90,45,120".
std::optional<Euler321> parseEulerDeg(const std::string& text) {
  std::istringstream in(text);
  std::optional<double> v[3];
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    if (n == 3 || !(v[n++] = decimalNumber(item))) {
      return std::nullopt;
    }
  }
  if (n != 3 || text.back() == ',') {
    return std::nullopt;
  }
  return Euler321{*v[0] * kRadPerDeg, *v[1] * kRadPerDeg, *v[2] * kRadPerDeg};
}

// Why an attitude is outside what SLEW_TO accepts (the dictionary's roll, pitch and yaw), or "".
std::string eulerRangeError(const std::string& text) {
  const Euler321 e = *parseEulerDeg(text);
  const double angles[3] = {e.roll, e.pitch, e.yaw};
  const char* const names[3] = {"roll", "pitch", "yaw"};
  const dictionary::Range ranges[3] = {dictionary::kAngle, dictionary::kPitch, dictionary::kAngle};
  for (int i = 0; i < 3; ++i) {
    const dictionary::Range& r = ranges[i];
    if (!dictionary::contains(r, angles[i])) {
      return "'" + text + "': " + names[i] + " is outside [" + human(r.min * kDegPerRad) + ", " +
             human(r.max * kDegPerRad) + "] deg (SLEW_TO's range)";
    }
  }
  return {};
}

// "all", or a comma list of distinct trial numbers 1..6.
std::optional<std::vector<int>> parseTrialList(const std::string& text) {
  const int count = static_cast<int>(sim::studyTrials().size());
  std::vector<int> list;
  if (text == "all") {
    for (int i = 1; i <= count; ++i) {
      list.push_back(i);
    }
    return list;
  }
  std::set<int> seen;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.size() != 1 || item[0] < '1' || item[0] > static_cast<char>('0' + count) ||
        !seen.insert(item[0] - '0').second) {
      return std::nullopt;
    }
    list.push_back(item[0] - '0');
  }
  if (list.empty() || text.back() == ',') {
    return std::nullopt;
  }
  return list;
}

// A flag taking one of a few names, each standing for a value: CLI11 keeps the name as typed
// (so a recorded command line reads back) and the callback sets the value from the table.
template <class T>
void addChoice(CLI::App& app, const std::string& flag, T& target,
               const std::vector<std::pair<std::string, T>>& table, const std::string& help) {
  std::vector<std::string> names;
  std::string fallback;
  for (const auto& [name, value] : table) {
    names.push_back(name);
    fallback = value == target ? name : fallback;
  }
  app.add_option_function<std::string>(
         flag,
         [&target, table](const std::string& given) {
           for (const auto& [name, value] : table) {
             target = name == given ? value : target;
           }
         },
         help)
      ->type_name(CLI::detail::type_name<T>())
      ->check(oneOf(names))
      ->default_str(fallback);
}

}  // namespace

CLI::Validator oneOf(const std::vector<std::string>& words) {
  std::string names;
  for (const std::string& w : words) {
    names += (names.empty() ? "" : "|") + w;
  }
  return CLI::Validator(
      [words, names](std::string& v) {
        return std::find(words.begin(), words.end(), v) != words.end()
                   ? std::string()
                   : "'" + v + "' is not one of " + names;
      },
      names);
}

std::optional<double> decimalNumber(const std::string& text) {
  static const std::regex kDecimal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  if (!std::regex_match(text, kDecimal)) {
    return std::nullopt;
  }
  const double x = std::strtod(text.c_str(), nullptr);
  return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}

std::string human(double value) {
  // The round-tripping fixed form when it is short or no longer than the scientific one.
  const auto shortest = [value](std::chars_format format) {
    char text[32];
    const std::to_chars_result r = std::to_chars(std::begin(text), std::end(text), value, format);
    return std::string(text, r.ptr);
  };
  std::string scientific = shortest(std::chars_format::scientific);  // "1e+12": "1e12"
  const std::size_t e = scientific.find('e');
  scientific = scientific.substr(0, e + 1) + std::to_string(std::stoi(scientific.substr(e + 1)));
  const std::string fixed =
      std::fabs(value) < 1e21 ? shortest(std::chars_format::fixed) : scientific;
  return fixed.size() <= std::max<std::size_t>(scientific.size(), 6) ? fixed : scientific;
}

CLI::Validator numberIn(double low, double high, bool low_closed) {
  const std::string interval = (low_closed ? "[" : "(") + human(low) + ", " + human(high) + "]";
  return CLI::Validator(
      [low, high, low_closed, interval](std::string& v) {
        const std::optional<double> x = decimalNumber(v);
        if (!x || !((low_closed ? *x >= low : *x > low) && *x <= high)) {
          return "'" + v + "' is not a decimal number in " + interval;
        }
        return std::string();
      },
      "NUMBER");
}

CLI::Validator wholeNumberIn(unsigned long long low, unsigned long long high) {
  return CLI::Validator(
      [low, high](std::string& v) {
        const bool digits =
            !v.empty() && v.size() <= 19 && v.find_first_not_of("0123456789") == std::string::npos;
        const unsigned long long x = digits ? std::strtoull(v.c_str(), nullptr, 10) : 0;
        if (!digits || x < low || x > high) {
          return "'" + v + "' is not a whole number in [" + std::to_string(low) + ", " +
                 std::to_string(high) + "]";
        }
        return std::string();
      },
      "WHOLE");
}

CLI::Validator nonEmptyPath() {
  return CLI::Validator(
      [](std::string& v) {
        return v.empty() ? std::string("an empty path names no file (leave the flag out instead)")
                         : std::string();
      },
      "PATH");
}

CLI::Option* addFlag(CLI::App& app, const std::string& name, bool& target,
                     const std::string& help) {
  return app.add_flag(name, target, help)->disable_flag_override();
}

std::vector<ErrorKind> ControllerFlags::errorKinds() const {
  switch (error) {
    case ErrorChoice::Euler:
      return {ErrorKind::Euler};
    case ErrorChoice::Manifold:
      return {ErrorKind::Manifold};
    case ErrorChoice::Gimbal:
      return {ErrorKind::Gimbal};
    case ErrorChoice::All:
      return {ErrorKind::Euler, ErrorKind::Manifold, ErrorKind::Gimbal};
    case ErrorChoice::Both:
      break;
  }
  return {ErrorKind::Euler, ErrorKind::Manifold};
}

ComponentConfig ControllerFlags::component(ErrorKind kind) const {
  const bool csm = vehicle == VehicleChoice::Csm;
  ComponentConfig c;
  c.controller = csm ? csm::controllerConfig(kind) : defaultControllerConfig(gains);
  c.controller.error = kind;
  c.controller.amgb_refresh = amgb_refresh;
  c.controller.feedback_linearization = feedback_linearization;
  c.controller.design_inertia = design_inertia;
  c.controller.k_q = k_q.value_or(c.controller.k_q);
  c.controller.k_w = k_w.value_or(c.controller.k_w);
  if (!torque_limit.empty()) {
    c.controller.torque_limited = true;
    c.controller.torque_limit_B = Vec3(torque_limit[0], torque_limit[1], torque_limit[2]);
  }
  c.reference.kind = reference;
  c.reference.slew_rate_max = slew_rate_deg_s * kRadPerDeg;
  c.reference.slew_accel_max = slew_accel_deg_s2 * kRadPerDeg;
  if (csm) {
    c.reference.profile = csm::referenceConfig().profile;
    c.csm.q_NP = fromEuler321(platform_321);
    c.csm.jet_law = jet_law;
  }
  return c;
}

void addControllerFlags(CLI::App& app, ControllerFlags& f, bool allowBoth) {
  std::vector<std::pair<std::string, ErrorChoice>> errors{{"euler", ErrorChoice::Euler},
                                                          {"gimbal", ErrorChoice::Gimbal},
                                                          {"manifold", ErrorChoice::Manifold}};
  if (allowBoth) {
    errors.emplace_back("both", ErrorChoice::Both);
    errors.emplace_back("all", ErrorChoice::All);
  } else {
    f.error = ErrorChoice::Manifold;
  }
  addChoice(app, "--error", f.error, errors,
            "Attitude error kind (gimbal: the AGC's, csm only; both: euler and manifold; all: the "
            "three)");
  addChoice<AmgbRefresh>(app, "--amgb-refresh", f.amgb_refresh,
                         {{"1hz", AmgbRefresh::OneHz}, {"period", AmgbRefresh::Period}},
                         "gimbal: AMGB evaluated from the measured gimbal angles once a second "
                         "(the AGC's) or every period");
  addChoice<bool>(app, "--fl", f.feedback_linearization, {{"on", true}, {"off", false}},
                  "Feedback linearization (gyroscopic cancellation and feedforward)");
  addChoice<DesignInertia>(
      app, "--design-inertia", f.design_inertia,
      {{"simplified", DesignInertia::Simplified}, {"full", DesignInertia::Full}},
      "Controller's design inertia J_m");
  addChoice<GainShape>(app, "--gains", f.gains,
                       {{"scalar", GainShape::Scalar}, {"inertia", GainShape::Inertia}},
                       "Gain shape: scalar K = k I (k_q 5e4, k_w 1e5) or inertia K = k J_m "
                       "(k_q 0.25, k_w 0.9)");
  app.add_option("--kq", f.k_q, "Attitude gain k_q (default by --gains)")
      ->check(numberIn(0.0, kMaxGain));
  app.add_option("--kw", f.k_w, "Rate gain k_w (default by --gains)")
      ->check(numberIn(0.0, kMaxGain));
  app.add_option("--torque-limit", f.torque_limit,
                 "Per-axis torque limits Lx,Ly,Lz [N·m]; the vector is scaled to fit")
      ->delimiter(',')
      ->expected(3)
      ->check(numberIn(0.0, 1e12));
  addChoice<ReferenceKind>(app, "--reference", f.reference,
                           {{"step", ReferenceKind::Step}, {"slew", ReferenceKind::Slew}},
                           "Reference: step, or rest-to-rest eigenaxis slew");
  // The bounds SLEW_TO takes from ground, so a configured slew is one a command could ask for.
  app.add_option("--slew-rate-deg-s", f.slew_rate_deg_s, "Slew rate limit [deg/s]")
      ->check(
          numberIn(dictionary::kSlewRate.min * kDegPerRad, dictionary::kSlewRate.max * kDegPerRad))
      ->capture_default_str();
  app.add_option("--slew-accel-deg-s2", f.slew_accel_deg_s2, "Slew acceleration limit [deg/s²]")
      ->check(numberIn(dictionary::kSlewAccel.min * kDegPerRad,
                       dictionary::kSlewAccel.max * kDegPerRad))
      ->capture_default_str();
}

const std::vector<std::pair<std::string, JetLaw>>& jetLaws() {
  static const std::vector<std::pair<std::string, JetLaw>> laws{
      {"pd", JetLaw::Pd},
      {"phase-plane", JetLaw::PhasePlane},
      {"phase-plane-wide", JetLaw::PhasePlaneWide}};
  return laws;
}

std::string jetLawName(JetLaw law) {
  for (const auto& [name, value] : jetLaws()) {
    if (value == law) {
      return name;
    }
  }
  return "?";
}

void addVehicleFlags(CLI::App& app, ControllerFlags& f) {
  addChoice<VehicleChoice>(app, "--vehicle", f.vehicle,
                           {{"ideal", VehicleChoice::Ideal}, {"csm", VehicleChoice::Csm}},
                           "ideal: the study's (continuous torque, true state, 50 Hz); csm: RCS "
                           "jets, IMU gimbal angles, rate observer, 10 Hz, slews at 0.5 deg/s");
  app.add_option_function<std::string>(
         "--platform-euler-deg", [&f](const std::string& v) { f.platform_321 = *parseEulerDeg(v); },
         "csm: the IMU platform's alignment q_NP, 3-2-1 R,P,Y [deg] (default 0,0,0: P = N)")
      ->check(CLI::Validator(
          [](std::string& v) {
            return parseEulerDeg(v) ? eulerRangeError(v)
                                    : "'" + v + "' is not three finite numbers R,P,Y";
          },
          "R,P,Y"));
  addChoice<JetLaw>(app, "--jet-law", f.jet_law, jetLaws(),
                    "csm: pd fires the PD's torque through the jet selection; phase-plane the "
                    "AGC's phase-plane switching per axis, deadband ±0.5 deg (phase-plane-wide: "
                    "±5 deg)");
}

namespace {
constexpr double kCsmMaxSlewRateDegS = 2.0;  //!< KALCMANU's fastest
constexpr double kCsmDurationS = 300.0;

bool given(const CLI::App& app, const std::string& flag) {
  const CLI::Option* option = app.get_option_no_throw(flag);
  return option != nullptr && option->count() > 0;
}
}  // namespace

std::string applyVehicle(const CLI::App& app, ControllerFlags& c, TrialFlags* trials) {
  const std::vector<ErrorKind> kinds = c.errorKinds();
  const bool gimbal = std::find(kinds.begin(), kinds.end(), ErrorKind::Gimbal) != kinds.end();
  if (!gimbal && given(app, "--amgb-refresh")) {
    return "--amgb-refresh applies to the gimbal error only (--error gimbal or all)";
  }
  if (gimbal && c.vehicle == VehicleChoice::Ideal) {
    return "--error " + std::string(c.error == ErrorChoice::All ? "all" : "gimbal") +
           " needs --vehicle csm: the gimbal error takes the IMU's gimbal angles (CDU counts), "
           "which the ideal vehicle does not have";
  }
  if (c.vehicle == VehicleChoice::Ideal) {
    for (const char* flag : {"--platform-euler-deg", "--fail-off", "--fail-on"}) {
      if (given(app, flag)) {
        return std::string(flag) + " needs --vehicle csm";
      }
    }
    if (c.jet_law != JetLaw::Pd) {
      return "--jet-law " + jetLawName(c.jet_law) +
             " needs --vehicle csm: the ideal vehicle has no jets (its law is the PD's torque)";
    }
    return {};
  }
  if (trials != nullptr && trials->failures.off && trials->failures.on &&
      trials->failures.off->jet == trials->failures.on->jet) {
    return "--fail-off and --fail-on name the same jet " + jetName(trials->failures.on->jet) +
           ": a jet fails one way";
  }
  if (given(app, "--gains")) {
    return "--gains does not apply to --vehicle csm: it flies the csm gain set (--kq, --kw "
           "override its gains)";
  }
  c.reference = given(app, "--reference") ? c.reference : csm::referenceConfig().kind;
  c.slew_rate_deg_s = given(app, "--slew-rate-deg-s") ? c.slew_rate_deg_s : csm::kSlewRateDeg;
  c.slew_accel_deg_s2 =
      given(app, "--slew-accel-deg-s2") ? c.slew_accel_deg_s2 : csm::kSlewAccelDeg;
  if (c.slew_rate_deg_s > kCsmMaxSlewRateDegS) {
    return "--slew-rate-deg-s " + human(c.slew_rate_deg_s) + " is above " +
           human(kCsmMaxSlewRateDegS) +
           ", the fastest csm slew (KALCMANU offered 0.05, 0.2, 0.5 and 2 deg/s)";
  }
  if (trials == nullptr) {
    return {};
  }
  const double rate_hz = 1.0 / rcs::kPeriod_s;
  if (given(app, "--rate") && trials->rate_hz != rate_hz) {
    return "--vehicle csm runs at 10 Hz (its DAP period is 0.1 s), not --rate " +
           human(trials->rate_hz);
  }
  trials->rate_hz = rate_hz;
  trials->duration_s = given(app, "--duration") ? trials->duration_s : kCsmDurationS;
  return trials->timingError();
}

std::vector<sim::RunSpec> TrialFlags::runs(bool trialsGiven) const {
  std::vector<sim::RunSpec> runs;
  if (trialsGiven || targets_deg.empty()) {
    const std::vector<sim::RunSpec> study = sim::studyTrials();
    const std::vector<int> selected = parseTrialList(trials).value_or(std::vector<int>{});
    for (int i : selected) {
      runs.push_back(study[static_cast<std::size_t>(i - 1)]);
    }
  }
  int index = 1;
  for (const std::string& t : targets_deg) {
    runs.push_back(sim::userTarget(index++, *parseEulerDeg(t)));
  }
  for (sim::RunSpec& run : runs) {
    run.commands = script;
  }
  return runs;
}

std::string TrialFlags::loadScript() {
  if (commands_file.empty()) {
    return {};
  }
  sim::CommandScript s = sim::readCommandScript(commands_file, timing());
  script = std::move(s.commands);
  return s.error.empty() ? std::string() : "--commands: " + s.error;
}

std::string TrialFlags::timingError() const {
  const double steps = duration_s * rate_hz;
  const std::string given = "--duration " + human(duration_s) + " at --rate " + human(rate_hz);
  if (std::fabs(steps - std::round(steps)) > 1e-9 * steps) {
    return given + " is not a whole number of control periods; duration x rate must be an integer";
  }
  if (std::round(steps) < 1.0) {
    return given + " is less than one control period; duration x rate must be at least 1";
  }
  return {};
}

CLI::Option* addTrialFlags(CLI::App& app, TrialFlags& f) {
  CLI::Option* trials =
      app.add_option("--trials", f.trials, "Study trials: all, or a list such as 1,3,5")
          ->check(CLI::Validator(
              [](std::string& v) {
                return parseTrialList(v) ? std::string()
                                         : "'" + v +
                                               "' is not 'all' or distinct numbers 1-6 "
                                               "separated by commas";
              },
              "all|LIST"))
          ->capture_default_str();
  app.add_option("--target-euler-deg", f.targets_deg,
                 "Extra step target R,P,Y (3-2-1, degrees); repeatable, runs named target1, "
                 "target2, ...; without --trials only these run")
      ->check(CLI::Validator(
          [](std::string& v) {
            return parseEulerDeg(v) ? std::string()
                                    : "'" + v + "' is not three finite numbers R,P,Y";
          },
          "R,P,Y"))
      ->allow_extra_args(false);
  app.add_option("--commands", f.commands_file,
                 "Ground commands to play in every run: a script of 'time opcode args' lines "
                 "(sim/README.md, \"Command scripts\")")
      ->check(nonEmptyPath());
  addFailureFlags(app, f);
  addTimingFlags(app, f);
  return trials;
}

std::optional<int> parseJet(const std::string& name) {
  const std::string_view quads(rcs::kQuadNames);
  if (name.size() != 2 || quads.find(name[0]) == std::string_view::npos || name[1] < '1' ||
      name[1] > '0' + rcs::kJetsPerQuad) {
    return std::nullopt;
  }
  return rcs::jetIndex(static_cast<int>(quads.find(name[0])), name[1] - '0');
}

std::string jetName(int jet) {
  return std::string(1, rcs::kQuadNames[jet / rcs::kJetsPerQuad]) +
         std::to_string(jet % rcs::kJetsPerQuad + 1);
}

namespace {
//! JET@T: a jet name and a time [s], finite and not negative.
std::optional<sim::JetFailure> parseFailure(const std::string& text) {
  const std::size_t at = text.find('@');
  if (at == std::string::npos) {
    return std::nullopt;
  }
  const std::optional<int> jet = parseJet(text.substr(0, at));
  const std::optional<double> t = decimalNumber(text.substr(at + 1));
  if (!jet || !t || *t < 0.0) {
    return std::nullopt;
  }
  return sim::JetFailure{*jet, *t};
}

void addFailureFlag(CLI::App& app, const std::string& flag, std::optional<sim::JetFailure>& target,
                    const std::string& help) {
  app.add_option_function<std::string>(
         flag, [&target](const std::string& v) { target = parseFailure(v); }, help)
      ->check(CLI::Validator(
          [](std::string& v) {
            return parseFailure(v) ? std::string()
                                   : "'" + v +
                                         "' is not JET@T: a jet A1 ... D4 (quads A-D, jets "
                                         "1-4), then a time T >= 0 s, e.g. B3@40";
          },
          "JET@T"));
}
}  // namespace

void addFailureFlags(CLI::App& app, TrialFlags& f) {
  addFailureFlag(app, "--fail-off", f.failures.off,
                 "csm: the plant's jet JET never fires from T s on (JET@T, e.g. A1@30)");
  addFailureFlag(app, "--fail-on", f.failures.on,
                 "csm: the plant's jet JET fires every whole period from T s on, whatever the "
                 "FSW commands (JET@T, e.g. B3@40)");
}

CLI::Option* addTimingFlags(CLI::App& app, TrialFlags& f) {
  CLI::Option* duration = app.add_option("--duration", f.duration_s, "Trial duration [s]")
                              ->check(numberIn(0.0, 86400.0))
                              ->capture_default_str();
  app.add_option("--rate", f.rate_hz, "Control rate [Hz]")
      ->check(numberIn(0.0, 10000.0))
      ->capture_default_str();
  return duration;
}

// CLI11's check reads each part as strtol does (010 octal, 0x7f hex); the bridge compares
// its address with Host and Origin as written, so only the plain decimal form is taken.
CLI::Validator ipv4Address() {
  return CLI::Validator(
      [](std::string& v) {
        std::string checked = v;
        bool plain = CLI::ValidIPV4(checked).empty();
        for (std::size_t i = 0; i < v.size() && plain; ++i) {
          const bool leadingZero =
              v[i] == '0' && (i == 0 || v[i - 1] == '.') && i + 1 < v.size() && v[i + 1] != '.';
          plain =
              (std::isdigit(static_cast<unsigned char>(v[i])) != 0 || v[i] == '.') && !leadingZero;
        }
        return plain ? std::string()
                     : "'" + v +
                           "' is not an IPv4 address A.B.C.D (each 0-255, decimal, no leading "
                           "zeros)";
      },
      "IPV4");
}

void addParticipantFlags(CLI::App& app, BusFlags& f) {
  app.add_option("--domain", f.domain, "DDS domain id")
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.find_first_not_of("0123456789") == std::string::npos && !v.empty() &&
                           v.size() <= 3 && std::stoi(v) <= 232
                       ? std::string()
                       : "'" + v + "' is not a DDS domain id 0-232";
          },
          "0-232"))
      ->capture_default_str();
  app.add_option("--interface", f.interfaces,
                 "Local IPv4 address DDS may use (repeatable); default loopback 127.0.0.1 only")
      ->check(ipv4Address());
  app.add_option("--peer", f.peers, "Discovery peer IPv4 address (repeatable); default 127.0.0.1")
      ->check(ipv4Address());
}

void addBusFlags(CLI::App& app, BusFlags& f) {
  addParticipantFlags(app, f);
  addChoice<bus::RunMode>(
      app, "--mode", f.mode,
      {{"lockstep", bus::RunMode::Lockstep}, {"realtime", bus::RunMode::RealTime}},
      "lockstep: each state answered before the next (deterministic); "
      "realtime: wall-clock deadlines at --rate");
}

int usageError(const CLI::App& app, const std::string& message) {
  std::cerr << app.get_name() << ": " << message << " (see --help)\n";
  return exit_code::kUsage;
}

namespace {
// "--flag=VALUE" for a flag that takes no value: CLI11 would refuse it in words of its own.
std::string valueOnFlag(const CLI::App& app, int argc, char** argv) {
  for (const CLI::Option* o :
       app.get_options([](const CLI::Option* o) { return o->get_expected_max() == 0; })) {
    for (const std::string& name : o->get_lnames()) {
      for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]).rfind("--" + name + "=", 0) == 0) {
          return "--" + name + " takes no value";
        }
      }
    }
  }
  return {};
}
}  // namespace

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  if (const std::string e = valueOnFlag(app, argc, argv); !e.empty()) {
    return usageError(app, e);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return exit_code::kOk;
  } catch (const CLI::RequiredError& e) {
    // CLI11 checks what is required before what is unknown: an unknown flag is the cause.
    const std::vector<std::string> extras = app.remaining();
    return usageError(app,
                      extras.empty() ? std::string(e.what()) : CLI::ExtrasError(extras).what());
  } catch (const CLI::ParseError& e) {
    return usageError(app, e.what());
  }
  return std::nullopt;
}

}  // namespace acs::tools
