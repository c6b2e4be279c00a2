// The one definition of the flags shared by every host tool (acs-trials, acs-fsw,
// acs-plant, acs-sweep, tools/sil), so the same flag means the same thing everywhere.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "acs/bus/run_mode.hpp"
#include "acs/component.hpp"
#include "acs/sim/rcs_actuator.hpp"
#include "acs/sim/scenario.hpp"

namespace acs::tools {

//! --error: one kind, both (euler and manifold, the seed's pair) or all three.
enum class ErrorChoice { Euler, Manifold, Gimbal, Both, All };

//! The vehicle the component flies: the study's (continuous torque, truth, 50 Hz) or the CSM's
//! (RCS jets, IMU counts, rate observer, 10 Hz).
enum class VehicleChoice { Ideal, Csm };

struct ControllerFlags {
  VehicleChoice vehicle = VehicleChoice::Ideal;
  Euler321 platform_321{0.0, 0.0, 0.0};  //!< [rad] csm: the IMU's alignment q_NP (3-2-1)
  JetLaw jet_law = JetLaw::Pd;           //!< csm: how the jets are fired
  ErrorChoice error = ErrorChoice::Both;
  AmgbRefresh amgb_refresh = AmgbRefresh::OneHz;  //!< gimbal: AMGB once a second or every period
  bool feedback_linearization = true;
  DesignInertia design_inertia = DesignInertia::Simplified;
  GainShape gains = GainShape::Scalar;
  std::optional<double> k_q;
  std::optional<double> k_w;
  std::vector<double> torque_limit;  //!< [N·m] empty, or three limits
  ReferenceKind reference = ReferenceKind::Step;
  double slew_rate_deg_s = 10.0;   //!< SLEW_TO's fastest
  double slew_accel_deg_s2 = 1.0;  //!< SLEW_TO's largest

  std::vector<ErrorKind> errorKinds() const;
  //! The component configuration for one error kind (gains default by shape; for the csm,
  //! the csm gain set, trapezoidal slews and the platform alignment).
  ComponentConfig component(ErrorKind kind) const;
};

//! --error, --amgb-refresh, --fl, --design-inertia, --gains, --kq, --kw, --torque-limit,
//! --reference, --slew-*.
void addControllerFlags(CLI::App& app, ControllerFlags& flags, bool allowBoth);

//! The --jet-law names: pd, phase-plane, phase-plane-wide.
const std::vector<std::pair<std::string, JetLaw>>& jetLaws();
//! The --jet-law name of a law.
std::string jetLawName(JetLaw law);

//! --vehicle ideal|csm, --platform-euler-deg R,P,Y and --jet-law (csm only).
void addVehicleFlags(CLI::App& app, ControllerFlags& flags);

struct TrialFlags;

//! After parsing, for --vehicle csm: every flag not given takes the csm's default (trapezoidal
//! slews at 0.5 °/s and 0.05 °/s², and with trials: 10 Hz, 300 s). Returns why the flags do
//! not fit the vehicle (one line), or empty.
std::string applyVehicle(const CLI::App& app, ControllerFlags& controller, TrialFlags* trials);

struct TrialFlags {
  std::string trials = "all";
  std::vector<std::string> targets_deg;  //!< each "R,P,Y"
  double duration_s = 20.0;
  double rate_hz = 50.0;
  std::string commands_file;                 //!< --commands: ground's script, played every run
  std::vector<sim::ScriptedCommand> script;  //!< read by loadScript()
  sim::JetFailures failures;                 //!< csm: the plant's failed jets, in every run

  //! Reads --commands for the control rate; "" or the one-line error (FILE:LINE: reason).
  std::string loadScript();
  //! The selected study trials, then the user targets; only the targets if --trials was not given.
  std::vector<sim::RunSpec> runs(bool trialsGiven) const;
  sim::Timing timing() const { return sim::Timing{rate_hz, duration_s}; }
  //! Why duration · rate is not a whole number of steps, or empty.
  std::string timingError() const;
};

//! --trials, --target-euler-deg and the timing flags; returns --trials.
CLI::Option* addTrialFlags(CLI::App& app, TrialFlags& flags);

//! --fail-off JET@T and --fail-on JET@T (csm: a jet failed off or on from T s).
void addFailureFlags(CLI::App& app, TrialFlags& flags);

//! Jet `name` (A1 … D4) as rcs::jetIndex, or none.
std::optional<int> parseJet(const std::string& name);

//! The name (A1 … D4) of jet index j.
std::string jetName(int jet);

//! --duration, --rate; returns --duration.
CLI::Option* addTimingFlags(CLI::App& app, TrialFlags& flags);

struct BusFlags {
  unsigned domain = 0;
  std::vector<std::string> interfaces;  //!< empty: loopback only
  std::vector<std::string> peers;       //!< discovery peers; empty: 127.0.0.1
  bus::RunMode mode = bus::RunMode::Lockstep;
};

//! --domain, --interface, --peer: what a participant needs (acs-ground has no loop to pace).
void addParticipantFlags(CLI::App& app, BusFlags& flags);

//! The participant's flags and --mode.
void addBusFlags(CLI::App& app, BusFlags& flags);

//! Accepts an IPv4 address in plain dotted decimal ("127.0.0.1"; not "127.000.000.001").
CLI::Validator ipv4Address();

//! Accepts one of a few words; the message lists them ("one of a|b|c").
CLI::Validator oneOf(const std::vector<std::string>& words);

//! A finite decimal number as a person types it ("-0.5", "1e12"); no hex, no nan or inf.
std::optional<double> decimalNumber(const std::string& text);

//! The shortest text that reads back as the same double, with a plain exponent ("1e12").
std::string human(double value);

//! Accepts decimal numbers in (low, high], or [low, high] when low_closed; the message gives the
//! value as typed and the interval as a person writes it.
CLI::Validator numberIn(double low, double high, bool low_closed = false);

//! Accepts whole decimal numbers (digits only, no sign, no hex) in [low, high].
CLI::Validator wholeNumberIn(unsigned long long low, unsigned long long high);

//! Refuses an empty path: --out '' names no folder, and is not the flag left out.
CLI::Validator nonEmptyPath();

//! A flag that takes no value (--quiet=2 is an error, not a count).
CLI::Option* addFlag(CLI::App& app, const std::string& name, bool& target, const std::string& help);

//! Parses; returns an exit code when the tool must stop (0 after --help, 2 on a bad flag,
//! with one line on stderr saying what was wrong and what is allowed).
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

//! Reports a usage error found after parsing, in the same one-line form; returns 2.
int usageError(const CLI::App& app, const std::string& message);

}  // namespace acs::tools
