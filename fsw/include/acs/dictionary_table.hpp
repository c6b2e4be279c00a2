// The operations dictionary, declared once (fsw/README.md, "Dictionary"): every enumerated
// value, command with its arguments, telemetry channel and event with its values, as list
// macros. acs/dictionary_flight.hpp expands them into the flight's tables without a single
// string (opcodes, argument ranges, severities, throttling); acs/dictionary.hpp, in the
// host-only library acs_dictionary_text, expands the same rows with their names and meanings
// for the ground. A fact is added or changed here, in one row, and nowhere else.
//
//   ACS_DICTIONARY_VALUES(V)    V(enumeration, value, name, meaning)
//   ACS_DICTIONARY_COMMANDS(C, A)
//                               C(Opcode enumerator, name, meaning, refused_when, all_zero,
//                                 (A(name, unit, range, enumeration, meaning), ...))
//                               all_zero: what all-zero arguments mean when valid outside the
//                               ranges, or nullptr
//   ACS_DICTIONARY_CHANNELS(T)  T(Telemetry field, C++ type, initial value, unit, enumeration,
//                                 meaning): the rows of the Telemetry message
//                                 (acs/message_table.hpp)
//   ACS_DICTIONARY_EVENTS(E, V) E(EventId enumerator, name, Severity enumerator, throttled,
//                                 meaning, (V(name, unit, enumeration, meaning), ...))
//
// An enumeration is named by a string, or nullptr for none; "commands" names the command
// table itself (by opcode). Ranges are the named constants of acs/dictionary_flight.hpp.
#pragma once

// clang-format off

// ---- Enumerations: every named value, one enumeration after the other -----------------------
#define ACS_DICTIONARY_VALUES(V)                                                                \
  V("modes", Mode::Standby, "STANDBY",                                                          \
    "hold the attitude of the first valid state, or the one commanded")                         \
  V("modes", Mode::Track, "TRACK", "follow the target in force")                                \
  V("modes", Mode::Safe, "SAFE", "rate damping u = −K_ω ω on the last valid rate; zero torque without") \
                                                                                                \
  V("command_statuses", CommandStatus::Ok, "OK", "accepted; applied at this step boundary")      \
  V("command_statuses", CommandStatus::UnknownOpcode, "UNKNOWN_OPCODE", "no such opcode")        \
  V("command_statuses", CommandStatus::BadArgument, "BAD_ARGUMENT",                             \
    "an argument out of range, or a nonzero unused one")                                        \
  V("command_statuses", CommandStatus::Refused, "REFUSED",                                      \
    "valid, but not in the component's present state")                                         \
  V("command_statuses", CommandStatus::Duplicate, "DUPLICATE",                                  \
    "a sequence number already answered: not run again")                                        \
                                                                                                \
  V("severities", Severity::Diagnostic, "DIAGNOSTIC", "for developers")                         \
  V("severities", Severity::ActivityLo, "ACTIVITY_LO", "routine, low importance")               \
  V("severities", Severity::ActivityHi, "ACTIVITY_HI", "routine, worth an operator's eye")      \
  V("severities", Severity::WarningLo, "WARNING_LO", "off-nominal, recoverable")                \
  V("severities", Severity::WarningHi, "WARNING_HI", "off-nominal, the mission at risk")        \
  V("severities", Severity::Fatal, "FATAL", "the software cannot go on")                        \
                                                                                                \
  V("fault_bits", fault::kStateRejected, "STATE_REJECTED", "a state (csm: IMU sample) rejected") \
  V("fault_bits", fault::kStateMissing, "STATE_MISSING", "no fresh state this period")          \
  V("fault_bits", fault::kStateIgnored, "STATE_IGNORED", "a state not newer than the last")     \
  V("fault_bits", fault::kTargetRejected, "TARGET_REJECTED", "non-finite or |q_d| < 0.5")       \
  V("fault_bits", fault::kGimbalWarning, "GIMBAL_WARNING", "|measured pitch| > 70° (csm: MGA)") \
  V("fault_bits", fault::kGimbalAlarm, "GIMBAL_ALARM", "|measured pitch| > 85° (csm: MGA)")     \
  V("fault_bits", fault::kNotConfigured, "NOT_CONFIGURED", "step() before a valid configure()") \
  V("fault_bits", fault::kCycleSlip, "CYCLE_SLIP", "the executive missed its period")           \
                                                                                                \
  V("state_reject_reasons", StateRejectReason::NonFinite, "NON_FINITE", "a non-finite field")   \
  V("state_reject_reasons", StateRejectReason::NotUnit, "NOT_UNIT", "|‖q‖ − 1| > 1e−3")         \
  V("state_reject_reasons", StateRejectReason::TooFast, "TOO_FAST", "|ω| > 10 rad/s")           \
  V("state_reject_reasons", StateRejectReason::NotNewer, "NOT_NEWER",                           \
    "step not newer than the last accepted one")                                                \
  V("state_reject_reasons", StateRejectReason::ImuInvalid, "IMU_INVALID",                       \
    "the IMU says the platform is lost")                                                        \
  V("state_reject_reasons", StateRejectReason::CountOutOfRange, "COUNT_OUT_OF_RANGE",           \
    "a CDU count outside [−16384, 16383]")                                                      \
                                                                                                \
  V("target_reject_reasons", TargetRejectReason::NonFinite, "NON_FINITE", "a non-finite field") \
  V("target_reject_reasons", TargetRejectReason::TooSmall, "TOO_SMALL", "‖q_d‖ < 0.5")          \
  V("target_reject_reasons", TargetRejectReason::TooFast, "TOO_FAST", "|ω_d| > 10 rad/s")       \
  V("target_reject_reasons", TargetRejectReason::AccelTooHigh, "ACCEL_TOO_HIGH",                \
    "|ω̇_d| > 10 rad/s²")                                                                        \
                                                                                                \
  V("mode_causes", ModeCause::Inputs, "INPUTS", "the inputs (automatic)")                       \
  V("mode_causes", ModeCause::Command, "COMMAND", "a ground command")                           \
                                                                                                \
  V("jet_laws", JetLaw::Pd, "PD", "csm: the PD's torque through the jet selection")             \
  V("jet_laws", JetLaw::PhasePlane, "PHASE_PLANE",                                              \
    "csm: the AGC's phase-plane switching per control axis, deadband ±0.5°")                    \
  V("jet_laws", JetLaw::PhasePlaneWide, "PHASE_PLANE_WIDE", "csm: the phase plane, deadband ±5°")

// ---- Commands, by opcode ---------------------------------------------------------------------
#define ACS_DICTIONARY_COMMANDS(C, A)                                                           \
  C(Noop, "NOOP", "does nothing but answer OK", "never", nullptr, ())                           \
  C(SetMode, "SET_MODE",                                                                        \
    "selects the mode; a commanded SAFE stays until a command leaves it",                       \
    "not configured; STANDBY or TRACK without a valid attitude now; TRACK with no target in "   \
    "force",                                                                                    \
    nullptr,                                                                                    \
    (A("mode", "", kModeRange, "modes",                                                         \
       "STANDBY holds the attitude now, TRACK follows the target in force, SAFE damps the "     \
       "rate")))                                                                                \
  C(SlewTo, "SLEW_TO",                                                                          \
    "an eigenaxis slew from the attitude now to the 3-2-1 attitude (roll, pitch, yaw), at "     \
    "most at the given peak rate and acceleration; it becomes the target in force and the "     \
    "mode TRACK",                                                                               \
    "not configured; no valid attitude now; in SAFE",                                           \
    nullptr,                                                                                    \
    (A("roll", "rad", kAngle, nullptr, "3-2-1 roll of the target"),                             \
     A("pitch", "rad", kPitch, nullptr, "3-2-1 pitch of the target"),                           \
     A("yaw", "rad", kAngle, nullptr, "3-2-1 yaw of the target"),                               \
     A("rate", "rad/s", kSlewRate, nullptr, "peak slew rate"),                                  \
     A("accel", "rad/s²", kSlewAccel, nullptr, "peak slew acceleration")))                      \
  C(SetGains, "SET_GAINS",                                                                      \
    "sets the PD gains K_q = k_q·S and K_ω = k_w·S (S = I for scalar gains, the design "        \
    "inertia J_m for inertia-shaped ones), in range exactly when configure() accepts them",     \
    "not configured",                                                                           \
    nullptr,                                                                                    \
    (A("k_q", "N·m/rad or 1/s²", kGain, nullptr,                                                \
       "attitude gain (N·m/rad scalar; 1/s², ω_n², inertia-shaped)"),                           \
     A("k_w", "N·m·s/rad or 1/s", kGain, nullptr,                                               \
       "rate gain (N·m·s/rad scalar; 1/s, 2ζω_n, inertia-shaped)")))                            \
  C(SetTorqueLimit, "SET_TORQUE_LIMIT",                                                         \
    "limits the commanded torque per body axis (the vector scaled to fit), or removes the "     \
    "limit",                                                                                    \
    "not configured",                                                                           \
    "no limit",                                                                                 \
    (A("x", "N·m", kTorqueLimit, nullptr, "limit about body x"),                                \
     A("y", "N·m", kTorqueLimit, nullptr, "limit about body y"),                                \
     A("z", "N·m", kTorqueLimit, nullptr, "limit about body z")))                               \
  C(ClearCounters, "CLEAR_COUNTERS",                                                            \
    "zeroes rejected_states, rejected_targets, stale_steps, jet_firings, commands_accepted "    \
    "and commands_rejected; this command then counts as accepted",                              \
    "not configured",                                                                           \
    nullptr,                                                                                    \
    ())                                                                                         \
  C(SetJetEnable, "SET_JET_ENABLE",                                                             \
    "sets the jets the csm jet selection may fire from this step on (the quad switches); a "   \
    "couple with a disabled jet is replaced as fsw/README.md says; a new run enables all",      \
    "not configured; not the csm vehicle",                                                      \
    nullptr,                                                                                    \
    (A("mask", "", kJetMaskRange, nullptr, "bit j enables jet j: A1 = bit 0 … D4 = bit 15")))

// ---- Telemetry channels, in the order of the Telemetry fields --------------------------------
#define ACS_DICTIONARY_CHANNELS(T)                                                              \
  T(run, std::uint32_t, 0, "", nullptr, "run number of the answered state")                     \
  T(step, std::uint64_t, 0, "step", nullptr, "step number k of the answered state, t = k·h")    \
  T(mode, Mode, Mode::Standby, "", "modes", "the mode in force after this step")                \
  T(faults, std::uint32_t, 0, "", "fault_bits", "what happened on this step, one bit each")     \
  T(attitude_error, Vec3, Vec3::Zero(), "rad", nullptr, "e_q of the configured error kind")     \
  T(rate_error, Vec3, Vec3::Zero(), "rad/s", nullptr, "e_ω = ω − ω_r, in B")                    \
  T(error_angle, double, 0.0, "rad", nullptr, "geodesic angle |q ⊖ q_d| to the reference")      \
  T(torque_B, Vec3, Vec3::Zero(), "N·m", nullptr, "commanded torque (csm: the jets' period average)") \
  T(rejected_states, std::uint32_t, 0, "", nullptr, "invalid or not-newer states (csm: IMU samples)") \
  T(rejected_targets, std::uint32_t, 0, "", nullptr, "targets rejected")                        \
  T(stale_steps, std::uint32_t, 0, "", nullptr, "periods without a fresh state")                \
  T(omega_est_B, Vec3, Vec3::Zero(), "rad/s", nullptr, "the rate the law used (csm: estimated)") \
  T(jets_on, std::uint16_t, 0, "", nullptr, "jets firing this period (csm)")                    \
  T(jet_firings, std::uint32_t, 0, "", nullptr, "jet starts since reset (csm)")                 \
  T(commands_accepted, std::uint32_t, 0, "", nullptr, "ground commands answered OK")            \
  T(commands_rejected, std::uint32_t, 0, "", nullptr, "ground commands answered otherwise")                \
  T(law_valid, std::uint8_t, 0, "", nullptr, "1: the law ran on this step; 0: its four fields are zero")

// ---- Events, by id, each with its values (at most kEventValues) ------------------------------
// Values that several events share, one row each.
#define ACS_DICTIONARY_COUNT(V) V("count", "", nullptr, "rejections in the streak so far")
#define ACS_DICTIONARY_STREAK_ENDED(V)                                                          \
  V("streak_ended", "", nullptr, "1: an accepted input ended the streak; 0: it goes on")
#define ACS_DICTIONARY_PITCH_AT_EDGE(V)                                                         \
  V("pitch", "rad", nullptr, "measured pitch (csm: MGA) at the edge")
#define ACS_DICTIONARY_SEQ(V) V("seq", "", nullptr, "the command's sequence number")
#define ACS_DICTIONARY_OPCODE(V) V("opcode", "", "commands", "the command's opcode")
#define ACS_DICTIONARY_MODE_CAUSE(V) V("cause", "", "mode_causes", "what changed the mode")

#define ACS_DICTIONARY_EVENTS(E, V)                                                             \
  E(ModeChanged, "MODE_CHANGED", ActivityHi, false,                                             \
    "the mode changed (SAFE_ENTERED or SAFE_EXITED follows when SAFE is involved)",             \
    (V("mode", "", "modes", "the new mode"),                                                    \
     V("previous_mode", "", "modes", "the mode before"),                                        \
     ACS_DICTIONARY_MODE_CAUSE(V)))                                                             \
  E(SafeEntered, "SAFE_ENTERED", WarningHi, false,                                              \
    "SAFE entered: after 5 consecutive invalid or missing inputs, or by command",               \
    (ACS_DICTIONARY_MODE_CAUSE(V),                                                              \
     V("bad_in_row", "", nullptr, "consecutive invalid or missing inputs"),                     \
     V("has_attitude", "", nullptr, "1: damping the last valid rate; 0: zero torque")))         \
  E(SafeExited, "SAFE_EXITED", ActivityHi, false,                                               \
    "SAFE left: after 3 consecutive valid inputs, or by command",                               \
    (V("mode", "", "modes", "the new mode"),                                                    \
     ACS_DICTIONARY_MODE_CAUSE(V),                                                              \
     V("steps_in_safe", "step", nullptr, "steps spent in SAFE")))                               \
  E(StateRejected, "STATE_REJECTED", WarningLo, true,                                           \
    "a state (csm: IMU sample) rejected; throttled: the first of a streak, every 50th, "        \
    "and the end of the streak when some went unreported",                                      \
    (ACS_DICTIONARY_COUNT(V),                                                                   \
     ACS_DICTIONARY_STREAK_ENDED(V),                                                            \
     V("reason", "", "state_reject_reasons", "why the latest one was rejected"),                \
     V("input_step", "step", nullptr, "the latest rejected input's own step number")))          \
  E(TargetRejected, "TARGET_REJECTED", WarningLo, true,                                         \
    "a target rejected, the previous one kept; throttled like STATE_REJECTED",                  \
    (ACS_DICTIONARY_COUNT(V),                                                                   \
     ACS_DICTIONARY_STREAK_ENDED(V),                                                            \
     V("reason", "", "target_reject_reasons", "why the latest one was rejected"),               \
     V("target_seq", "", nullptr, "the latest rejected target's sequence number")))             \
  E(GimbalWarningOn, "GIMBAL_WARNING_ON", WarningLo, false,                                     \
    "|measured pitch| rose above 70° (csm: MGA)", (ACS_DICTIONARY_PITCH_AT_EDGE(V)))            \
  E(GimbalWarningOff, "GIMBAL_WARNING_OFF", ActivityLo, false,                                  \
    "|measured pitch| back at or below 70°", (ACS_DICTIONARY_PITCH_AT_EDGE(V)))                 \
  E(GimbalAlarmOn, "GIMBAL_ALARM_ON", WarningHi, false,                                         \
    "|measured pitch| rose above 85° (csm: MGA)", (ACS_DICTIONARY_PITCH_AT_EDGE(V)))            \
  E(GimbalAlarmOff, "GIMBAL_ALARM_OFF", ActivityLo, false,                                      \
    "|measured pitch| back at or below 85°", (ACS_DICTIONARY_PITCH_AT_EDGE(V)))                 \
  E(ImuLost, "IMU_LOST", WarningHi, false,                                                      \
    "the IMU's platform is lost for the rest of the run (csm): no attitude",                    \
    (V("mga", "rad", nullptr, "MGA of the last valid sample"),                                  \
     V("last_valid_step", "step", nullptr, "step of the last valid sample")))                   \
  E(CommandAccepted, "COMMAND_ACCEPTED", ActivityHi, false, "a ground command answered OK",     \
    (ACS_DICTIONARY_SEQ(V), ACS_DICTIONARY_OPCODE(V)))                                          \
  E(CommandRejected, "COMMAND_REJECTED", WarningLo, false,                                      \
    "a ground command answered otherwise",                                                      \
    (ACS_DICTIONARY_SEQ(V),                                                                     \
     ACS_DICTIONARY_OPCODE(V),                                                                  \
     V("status", "", "command_statuses", "the answer"),                                         \
     V("argument", "", nullptr, "index of the bad argument; 255 for none")))                    \
  E(EventsLost, "EVENTS_LOST", WarningLo, false,                                                \
    "events lost since the last drain (written after the drained ones)",                        \
    (V("overwritten", "", nullptr, "overwritten in a full ring before a drain"),                \
     V("dropped", "", nullptr, "refused by the per-step bound")))                               \
  E(JetFailedOn, "JET_FAILED_ON", WarningHi, false,                                             \
    "a jet found failed on (csm): its set taken out of the jet selection, its torque "          \
    "countered by the others for the rest of the run",                                          \
    (V("jet", "", nullptr, "the jet matching the residual best (A1 = 0 … D4 = 15)"),            \
     V("disabled", "", nullptr, "the jets taken out: its set, bit j for jet j"),                \
     V("candidates", "", nullptr, "jets in the set: more than 1, their torques are the same"),  \
     V("residual", "N·m", nullptr, "the unexplained torque at isolation")))

//! The rows of a parenthesized list, as a comma-separated list (empty for "()").
#define ACS_DICTIONARY_ROWS(...) __VA_ARGS__
//! A row counted (0 ACS_DICTIONARY_VALUES(ACS_DICTIONARY_ONE) is the number of values), or
//! dropped: the sizes of the expanded tables, spelled out (GCC places a constexpr std::array
//! whose size is deduced in writable .data).
// NOLINTNEXTLINE(bugprone-macro-parentheses): a term of the sum "0 +1 +1 ...", by design
#define ACS_DICTIONARY_ONE(...) +1
#define ACS_DICTIONARY_SKIP(...)

// clang-format on
