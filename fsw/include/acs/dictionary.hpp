// The operations dictionary (fsw/README.md, "Dictionary"): every command with its arguments,
// every telemetry channel, every event and the enumerations they name, as constexpr tables.
// The dispatcher validates with these ranges and the event log takes its severities from
// here, so what the ground reads (acs-dictionary exports these tables) is what flies.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "acs/commands.hpp"
#include "acs/controller.hpp"
#include "acs/events.hpp"
#include "acs/messages.hpp"
#include "acs/units.hpp"

namespace acs::dictionary {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

//! Allowed values of an argument: finite, in [min, max] or (min, max].
struct Range {
  double min;
  double max;  //!< kUnbounded: any finite value above min
  bool min_exclusive;
  bool integer;  //!< whole numbers only
};

inline bool contains(const Range& r, double x) {
  const bool above = r.min_exclusive ? x > r.min : x >= r.min;
  return std::isfinite(x) && above && x <= r.max && (!r.integer || std::floor(x) == x);
}

//! A name for a value of an integer argument, event value or channel, in an enumeration.
struct NamedValue {
  const char* enumeration;
  std::uint32_t value;
  const char* name;
  const char* meaning;
};

struct ArgumentInfo {
  const char* name;
  const char* unit;  //!< SI; "" for a pure number
  Range range;
  const char* enumeration;  //!< the enumeration naming its values, or nullptr
  const char* meaning;
};

struct CommandInfo {
  Opcode opcode;
  const char* name;
  const char* meaning;
  const char* refused_when;
  std::size_t arg_count;  //!< the arguments after these must be zero
  std::array<ArgumentInfo, kCommandArgs> args;
  const char* all_zero;  //!< what all-zero arguments mean when valid outside the ranges
};

struct ChannelInfo {
  const char* name;  //!< the Telemetry field
  const char* type;  //!< u8, u16, u32, u64, f64 or vec3 (three f64: x, y, z)
  const char* unit;
  const char* enumeration;  //!< or nullptr
  const char* meaning;
};

struct ValueInfo {
  const char* name;  //!< nullptr: the value is unused (always 0)
  const char* unit;
  const char* enumeration;  //!< or nullptr
  const char* meaning;
};

struct EventInfo {
  EventId id;
  const char* name;
  Severity severity;
  bool throttled;
  const char* meaning;
  std::array<ValueInfo, kEventValues> values;
};

// ---- Enumerations -------------------------------------------------------------------------

//! Every named value, one enumeration after the other. An argument, channel or event value
//! names its enumeration; "commands" names the command table itself (by opcode).
inline constexpr std::array<NamedValue, 34> kNamedValues{{
    {"modes", 0, "STANDBY", "hold the attitude of the first valid state, or the one commanded"},
    {"modes", 1, "TRACK", "follow the target in force"},
    {"modes", 2, "SAFE", "rate damping u = −K_ω ω on the last valid rate; zero torque without"},

    {"command_statuses", 0, "OK", "accepted; applied at this step boundary"},
    {"command_statuses", 1, "UNKNOWN_OPCODE", "no such opcode"},
    {"command_statuses", 2, "BAD_ARGUMENT", "an argument out of range, or a nonzero unused one"},
    {"command_statuses", 3, "REFUSED", "valid, but not in the component's present state"},
    {"command_statuses", 4, "DUPLICATE", "a sequence number already answered: not run again"},

    {"severities", 0, "DIAGNOSTIC", "for developers"},
    {"severities", 1, "ACTIVITY_LO", "routine, low importance"},
    {"severities", 2, "ACTIVITY_HI", "routine, worth an operator's eye"},
    {"severities", 3, "WARNING_LO", "off-nominal, recoverable"},
    {"severities", 4, "WARNING_HI", "off-nominal, the mission at risk"},
    {"severities", 5, "FATAL", "the software cannot go on"},

    {"fault_bits", fault::kStateRejected, "STATE_REJECTED", "a state (csm: IMU sample) rejected"},
    {"fault_bits", fault::kStateMissing, "STATE_MISSING", "no fresh state this period"},
    {"fault_bits", fault::kStateIgnored, "STATE_IGNORED", "a state not newer than the last"},
    {"fault_bits", fault::kTargetRejected, "TARGET_REJECTED", "non-finite or |q_d| < 0.5"},
    {"fault_bits", fault::kGimbalWarning, "GIMBAL_WARNING", "|measured pitch| > 70° (csm: MGA)"},
    {"fault_bits", fault::kGimbalAlarm, "GIMBAL_ALARM", "|measured pitch| > 85° (csm: MGA)"},
    {"fault_bits", fault::kNotConfigured, "NOT_CONFIGURED", "step() before a valid configure()"},
    {"fault_bits", fault::kCycleSlip, "CYCLE_SLIP", "the executive missed its period"},

    {"state_reject_reasons", 0, "NON_FINITE", "a non-finite field"},
    {"state_reject_reasons", 1, "NOT_UNIT", "|‖q‖ − 1| > 1e−3"},
    {"state_reject_reasons", 2, "TOO_FAST", "|ω| > 10 rad/s"},
    {"state_reject_reasons", 3, "NOT_NEWER", "step not newer than the last accepted one"},
    {"state_reject_reasons", 4, "IMU_INVALID", "the IMU says the platform is lost"},
    {"state_reject_reasons", 5, "COUNT_OUT_OF_RANGE", "a CDU count outside [−16384, 16383]"},

    {"target_reject_reasons", 0, "NON_FINITE", "a non-finite field"},
    {"target_reject_reasons", 1, "TOO_SMALL", "‖q_d‖ < 0.5"},
    {"target_reject_reasons", 2, "TOO_FAST", "|ω_d| > 10 rad/s"},
    {"target_reject_reasons", 3, "ACCEL_TOO_HIGH", "|ω̇_d| > 10 rad/s²"},

    {"mode_causes", 0, "INPUTS", "the inputs (automatic)"},
    {"mode_causes", 1, "COMMAND", "a ground command"},
}};

//! The name of `value` in `enumeration`, or nullptr (for host tools: a linear search).
inline const char* nameOf(const char* enumeration, std::uint32_t value) {
  for (const NamedValue& v : kNamedValues) {
    if (std::strcmp(v.enumeration, enumeration) == 0 && v.value == value) {
      return v.name;
    }
  }
  return nullptr;
}

// ---- Commands -----------------------------------------------------------------------------

constexpr Range kAngle{-kPi, kPi, false, false};
constexpr Range kPitch{-kPi / 2.0, kPi / 2.0, false, false};
constexpr Range kSlewRate{0.0, CommandLimits::kMaxSlewRate, true, false};
constexpr Range kSlewAccel{0.0, CommandLimits::kMaxSlewAccel, true, false};
constexpr Range kGain{0.0, kMaxGain, true, false};
constexpr Range kTorqueLimit{0.0, kUnbounded, true, false};

inline constexpr std::array<CommandInfo, 6> kCommands{{
    {Opcode::Noop, "NOOP", "does nothing but answer OK", "never", 0, {}, nullptr},
    {Opcode::SetMode,
     "SET_MODE",
     "selects the mode; a commanded SAFE stays until a command leaves it",
     "not configured; STANDBY or TRACK without a valid attitude now; TRACK with no target in "
     "force",
     1,
     {{{"mode",
        "",
        {0.0, 2.0, false, true},
        "modes",
        "STANDBY holds the attitude now, TRACK follows the target in force, SAFE damps the "
        "rate"}}},
     nullptr},
    {Opcode::SlewTo,
     "SLEW_TO",
     "an eigenaxis slew from the attitude now to the 3-2-1 attitude (roll, pitch, yaw), at "
     "most at the given peak rate and acceleration; it becomes the target in force and the "
     "mode TRACK",
     "not configured; no valid attitude now; in SAFE",
     5,
     {{{"roll", "rad", kAngle, nullptr, "3-2-1 roll of the target"},
       {"pitch", "rad", kPitch, nullptr, "3-2-1 pitch of the target"},
       {"yaw", "rad", kAngle, nullptr, "3-2-1 yaw of the target"},
       {"rate", "rad/s", kSlewRate, nullptr, "peak slew rate"},
       {"accel", "rad/s²", kSlewAccel, nullptr, "peak slew acceleration"}}},
     nullptr},
    {Opcode::SetGains,
     "SET_GAINS",
     "sets the PD gains K_q = k_q·S and K_ω = k_w·S (S = I for scalar gains, the design "
     "inertia J_m for inertia-shaped ones), in range exactly when configure() accepts them",
     "not configured",
     2,
     {{{"k_q", "N·m/rad or 1/s²", kGain, nullptr,
        "attitude gain (N·m/rad scalar; 1/s², ω_n², inertia-shaped)"},
       {"k_w", "N·m·s/rad or 1/s", kGain, nullptr,
        "rate gain (N·m·s/rad scalar; 1/s, 2ζω_n, inertia-shaped)"}}},
     nullptr},
    {Opcode::SetTorqueLimit,
     "SET_TORQUE_LIMIT",
     "limits the commanded torque per body axis (the vector scaled to fit), or removes the "
     "limit",
     "not configured",
     3,
     {{{"x", "N·m", kTorqueLimit, nullptr, "limit about body x"},
       {"y", "N·m", kTorqueLimit, nullptr, "limit about body y"},
       {"z", "N·m", kTorqueLimit, nullptr, "limit about body z"}}},
     "no limit"},
    {Opcode::ClearCounters,
     "CLEAR_COUNTERS",
     "zeroes rejected_states, rejected_targets, stale_steps, commands_accepted and "
     "commands_rejected; this command then counts as accepted",
     "not configured",
     0,
     {},
     nullptr},
}};

//! True for the enumerators of Opcode. No default: an opcode added to the enum breaks the
//! build here (-Wswitch) until it is listed, then the static_assert below until it has an
//! entry in kCommands.
constexpr bool isOpcode(std::uint16_t raw) {
  switch (static_cast<Opcode>(raw)) {
    case Opcode::Noop:
    case Opcode::SetMode:
    case Opcode::SlewTo:
    case Opcode::SetGains:
    case Opcode::SetTorqueLimit:
    case Opcode::ClearCounters:
      return true;
  }
  return false;
}

// ---- Telemetry channels -------------------------------------------------------------------

inline constexpr std::array<ChannelInfo, 16> kChannels{{
    {"run", "u32", "", nullptr, "run number of the answered state"},
    {"step", "u64", "step", nullptr, "step number k of the answered state, t = k·h"},
    {"mode", "u8", "", "modes", "the mode in force after this step"},
    {"faults", "u32", "", "fault_bits", "what happened on this step, one bit each"},
    {"attitude_error", "vec3", "rad", nullptr, "e_q of the configured error kind"},
    {"rate_error", "vec3", "rad/s", nullptr, "e_ω = ω − ω_r, in B"},
    {"error_angle", "f64", "rad", nullptr, "geodesic angle |q ⊖ q_d| to the reference"},
    {"torque_B", "vec3", "N·m", nullptr, "commanded torque (csm: the jets' period average)"},
    {"rejected_states", "u32", "", nullptr, "invalid or not-newer states (csm: IMU samples)"},
    {"rejected_targets", "u32", "", nullptr, "targets rejected"},
    {"stale_steps", "u32", "", nullptr, "periods without a fresh state"},
    {"omega_est_B", "vec3", "rad/s", nullptr, "the rate the law used (csm: estimated)"},
    {"jets_on", "u16", "", nullptr, "jets firing this period (csm)"},
    {"jet_firings", "u32", "", nullptr, "jet starts since reset (csm)"},
    {"commands_accepted", "u32", "", nullptr, "ground commands answered OK"},
    {"commands_rejected", "u32", "", nullptr, "ground commands answered otherwise"},
}};

// ---- Events -------------------------------------------------------------------------------

constexpr ValueInfo kCount{"count", "", nullptr, "rejections in the streak so far"};
constexpr ValueInfo kStreakEnded{"streak_ended", "", nullptr,
                                 "1: an accepted input ended the streak; 0: it goes on"};
constexpr ValueInfo kPitchAtEdge{"pitch", "rad", nullptr, "measured pitch (csm: MGA) at the edge"};
constexpr ValueInfo kSeq{"seq", "", nullptr, "the command's sequence number"};
constexpr ValueInfo kOpcode{"opcode", "", "commands", "the command's opcode"};
constexpr ValueInfo kModeCause{"cause", "", "mode_causes", "what changed the mode"};

inline constexpr std::array<EventInfo, 13> kEvents{{
    {EventId::ModeChanged,
     "MODE_CHANGED",
     Severity::ActivityHi,
     false,
     "the mode changed (SAFE_ENTERED or SAFE_EXITED follows when SAFE is involved)",
     {{{"mode", "", "modes", "the new mode"},
       {"previous_mode", "", "modes", "the mode before"},
       kModeCause,
       {}}}},
    {EventId::SafeEntered,
     "SAFE_ENTERED",
     Severity::WarningHi,
     false,
     "SAFE entered: after 5 consecutive invalid or missing inputs, or by command",
     {{kModeCause,
       {"bad_in_row", "", nullptr, "consecutive invalid or missing inputs"},
       {"has_attitude", "", nullptr, "1: damping the last valid rate; 0: zero torque"},
       {}}}},
    {EventId::SafeExited,
     "SAFE_EXITED",
     Severity::ActivityHi,
     false,
     "SAFE left: after 3 consecutive valid inputs, or by command",
     {{{"mode", "", "modes", "the new mode"},
       kModeCause,
       {"steps_in_safe", "step", nullptr, "steps spent in SAFE"},
       {}}}},
    {EventId::StateRejected,
     "STATE_REJECTED",
     Severity::WarningLo,
     true,
     "a state (csm: IMU sample) rejected; throttled: the first of a streak, every 50th, "
     "and the end of the streak when some went unreported",
     {{kCount,
       kStreakEnded,
       {"reason", "", "state_reject_reasons", "why the latest one was rejected"},
       {"input_step", "step", nullptr, "the latest rejected input's own step number"}}}},
    {EventId::TargetRejected,
     "TARGET_REJECTED",
     Severity::WarningLo,
     true,
     "a target rejected, the previous one kept; throttled like STATE_REJECTED",
     {{kCount,
       kStreakEnded,
       {"reason", "", "target_reject_reasons", "why the latest one was rejected"},
       {"target_seq", "", nullptr, "the latest rejected target's sequence number"}}}},
    {EventId::GimbalWarningOn,
     "GIMBAL_WARNING_ON",
     Severity::WarningLo,
     false,
     "|measured pitch| rose above 70° (csm: MGA)",
     {{kPitchAtEdge, {}, {}, {}}}},
    {EventId::GimbalWarningOff,
     "GIMBAL_WARNING_OFF",
     Severity::ActivityLo,
     false,
     "|measured pitch| back at or below 70°",
     {{kPitchAtEdge, {}, {}, {}}}},
    {EventId::GimbalAlarmOn,
     "GIMBAL_ALARM_ON",
     Severity::WarningHi,
     false,
     "|measured pitch| rose above 85° (csm: MGA)",
     {{kPitchAtEdge, {}, {}, {}}}},
    {EventId::GimbalAlarmOff,
     "GIMBAL_ALARM_OFF",
     Severity::ActivityLo,
     false,
     "|measured pitch| back at or below 85°",
     {{kPitchAtEdge, {}, {}, {}}}},
    {EventId::ImuLost,
     "IMU_LOST",
     Severity::WarningHi,
     false,
     "the IMU's platform is lost for the rest of the run (csm): no attitude",
     {{{"mga", "rad", nullptr, "MGA of the last valid sample"},
       {"last_valid_step", "step", nullptr, "step of the last valid sample"},
       {},
       {}}}},
    {EventId::CommandAccepted,
     "COMMAND_ACCEPTED",
     Severity::ActivityHi,
     false,
     "a ground command answered OK",
     {{kSeq, kOpcode, {}, {}}}},
    {EventId::CommandRejected,
     "COMMAND_REJECTED",
     Severity::WarningLo,
     false,
     "a ground command answered otherwise",
     {{kSeq,
       kOpcode,
       {"status", "", "command_statuses", "the answer"},
       {"argument", "", nullptr, "index of the bad argument; 255 for none"}}}},
    {EventId::EventsLost,
     "EVENTS_LOST",
     Severity::WarningLo,
     false,
     "events lost since the last drain (written after the drained ones)",
     {{{"overwritten", "", nullptr, "overwritten in a full ring before a drain"},
       {"dropped", "", nullptr, "refused by the per-step bound"},
       {},
       {}}}},
}};

constexpr const EventInfo& eventInfo(EventId id) { return kEvents[static_cast<std::size_t>(id)]; }

// ---- One entry per opcode and per event id, in order ---------------------------------------

constexpr bool commandsInOrder() {
  for (std::size_t i = 0; i < kCommands.size(); ++i) {
    if (static_cast<std::size_t>(kCommands[i].opcode) != i ||
        kCommands[i].arg_count > static_cast<std::size_t>(kCommandArgs)) {
      return false;
    }
  }
  return true;
}

constexpr bool commandsCoverOpcodes() {
  for (std::uint32_t raw = 0; raw <= 0xFFFFU; ++raw) {
    if (isOpcode(static_cast<std::uint16_t>(raw)) != (raw < kCommands.size())) {
      return false;
    }
  }
  return true;
}

constexpr bool eventsInOrder() {
  for (std::size_t i = 0; i < kEvents.size(); ++i) {
    if (static_cast<std::size_t>(kEvents[i].id) != i) {
      return false;
    }
  }
  return true;
}

constexpr bool namedValuesComplete() {
  for (std::size_t i = 0; i < kNamedValues.size(); ++i) {  // std::all_of: constexpr in C++20
    const NamedValue& v = kNamedValues[i];
    if (v.enumeration == nullptr || v.name == nullptr || v.meaning == nullptr) {
      return false;
    }
  }
  return true;
}

static_assert(namedValuesComplete(), "kNamedValues: an entry left empty (its size too large?)");
static_assert(commandsInOrder(), "kCommands: entry i must be opcode i");
static_assert(commandsCoverOpcodes(), "an Opcode without a kCommands entry, or the reverse");
static_assert(kEvents.size() == static_cast<std::size_t>(EventId::Count),
              "an EventId without a kEvents entry, or the reverse");
static_assert(eventsInOrder(), "kEvents: entry i must be event id i");

}  // namespace acs::dictionary
