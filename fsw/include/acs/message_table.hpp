// The fields of the flight's bus messages, declared once (interfaces/ICD.md, "Fields, units,
// frames"): one row per field, in wire order. acs/messages.hpp expands them into the plain
// structs; the bus expands the same rows into the IDL (generated at build time), the wire
// mapping, the ground's JSON and JSON Schemas and the ICD's tables. The telemetry's rows are
// the dictionary's channels (acs/dictionary_table.hpp): a channel is one row.
//
//   ACS_MESSAGES(M)   M(fsw struct, IDL type in module acs, rows, who sends it to whom, and what)
//   rows(F, W)        F(field, C++ type, initial value, unit, enumeration, meaning): a field of
//                     the struct and of the IDL type
//                     W(field, C++ type, unit, enumeration, meaning): a field of the IDL type
//                     only, which the bus fills
//
// A unit is "" for a pure number; an enumeration names the dictionary's (or nullptr), as in
// acs/dictionary_table.hpp. The IDL type of a field follows from its C++ type (an enum: octet).
#pragma once

#include "acs/dictionary_table.hpp"

// clang-format off

#define ACS_MESSAGE_STATE(F, W)                                                                 \
  F(run, std::uint32_t, 0, "", nullptr,                                                         \
    "run number; a new one from the plant in service resets the component")                     \
  F(step, std::uint64_t, 0, "step", nullptr,                                                    \
    "control step k, any value (the end of service is acs/run_end)")                             \
  F(t_s, double, 0.0, "s", nullptr, "k·h, the time of step k")                                  \
  F(q_NB, Quat, Quat::Identity(), "", nullptr,                                                  \
    "unit quaternion, Hamilton, scalar first (w, x, y, z): body → inertial")                    \
  F(omega_BN_B, Vec3, Vec3::Zero(), "rad/s", nullptr, "ω of B relative to N, in B")

#define ACS_MESSAGE_TORQUE(F, W)                                                                \
  F(run, std::uint32_t, 0, "", nullptr, "run number of the answered state")                     \
  F(step, std::uint64_t, 0, "step", nullptr, "step number of the answered state")               \
  F(torque_B, Vec3, Vec3::Zero(), "N·m", nullptr,                                               \
    "about the centre of mass, in B; held over [t_k, t_{k+1})")                                 \
  W(config_digest, std::uint64_t, "", nullptr,                                                  \
    "the digest of the run configuration the FSW flies; the plant checks it on every step")

#define ACS_MESSAGE_IMU(F, W)                                                                   \
  F(run, std::uint32_t, 0, "", nullptr, "run number, as on acs/state")                          \
  F(step, std::uint64_t, 0, "step", nullptr,                                                    \
    "DAP period k, any value (the end of service is acs/run_end)")                               \
  F(t_s, double, 0.0, "s", nullptr, "t_k = k·h of the sample, h = 0.1 s")                       \
  F(oga_cnt, std::int32_t, 0, "2⁻¹⁵ rev", nullptr,                                              \
    "CDU count of the outer gimbal angle, in [−16384, 16383]")                                  \
  F(iga_cnt, std::int32_t, 0, "2⁻¹⁵ rev", nullptr, "CDU count of the inner gimbal angle")       \
  F(mga_cnt, std::int32_t, 0, "2⁻¹⁵ rev", nullptr, "CDU count of the middle gimbal angle")      \
  F(valid, bool, false, "", nullptr,                                                            \
    "false once the platform is lost (|MGA| reached 85°), all three counts then 0")

#define ACS_MESSAGE_JETS(F, W)                                                                  \
  F(run, std::uint32_t, 0, "", nullptr, "run number of the answered sample")                    \
  F(step, std::uint64_t, 0, "step", nullptr, "step number of the answered sample")              \
  F(on_ticks, JetTicks, {}, "0.625 ms", nullptr,                                                \
    "on-time of jets A1 … D4 from the start of the period: 0 or 23 … 160")                      \
  W(config_digest, std::uint64_t, "", nullptr,                                                  \
    "the digest of the run configuration the FSW flies; the plant checks it on every step")

#define ACS_MESSAGE_TARGET(F, W)                                                                \
  F(seq, std::uint32_t, 0, "", nullptr, "the sender's number of the target; the FSW keeps the newest") \
  F(q_ND, Quat, Quat::Identity(), "", nullptr, "target attitude: target → inertial")            \
  F(omega_DN_D, Vec3, Vec3::Zero(), "rad/s", nullptr, "desired rate of D relative to N, in D")  \
  F(omega_dot_DN_D, Vec3, Vec3::Zero(), "rad/s²", nullptr,                                      \
    "desired acceleration of D relative to N, in D")

#define ACS_MESSAGE_TELEMETRY(F, W) ACS_DICTIONARY_CHANNELS(F)

#define ACS_MESSAGE_COMMAND(F, W)                                                               \
  F(seq, std::uint32_t, 0, "", nullptr,                                                         \
    "the sender's sequence number; one already answered is answered DUPLICATE")                 \
  F(opcode, std::uint16_t, 0, "", "commands",                                                   \
    "raw, so that an unknown one is answered UNKNOWN_OPCODE")                                   \
  F(args, CommandArgs, {}, "SI", nullptr,                                                       \
    "the arguments of the opcode (Dictionary: commands); unused ones 0")

#define ACS_MESSAGE_RESPONSE(F, W)                                                              \
  F(run, std::uint32_t, 0, "", nullptr, "the run that applied or refused the command")          \
  F(step, std::uint64_t, 0, "step", nullptr, "the step that applied or refused it")             \
  F(seq, std::uint32_t, 0, "", nullptr, "the command's sequence number")                        \
  F(opcode, std::uint16_t, 0, "", "commands", "the command's opcode")                           \
  F(status, CommandStatus, CommandStatus::Ok, "", "command_statuses",                           \
    "the answer; crosses as a number, so that an unknown one reaches the ground")               \
  F(argument, std::uint8_t, kNoArgument, "", nullptr,                                           \
    "BAD_ARGUMENT: index of the bad argument; otherwise 255 (kNoArgument)")

#define ACS_MESSAGE_EVENT(F, W)                                                                 \
  F(run, std::uint32_t, 0, "", nullptr, "the run it was raised in")                             \
  F(step, std::uint64_t, 0, "step", nullptr, "the step it was raised at")                       \
  F(id, std::uint16_t, 0, "", nullptr, "event id (Dictionary: events)")                         \
  F(severity, Severity, Severity::Diagnostic, "", "severities", "as F´ grades it")              \
  F(values, EventValues, {}, "by id", nullptr, "up to four numbers about it (Dictionary: events)")

//! The lockstep pairs of the two vehicles, then the ground's messages: the IDL's order.
#define ACS_MESSAGES_IDEAL(M)                                                                   \
  M(StateIn, AttitudeState, ACS_MESSAGE_STATE, "plant -> FSW: the measured state")              \
  M(TorqueOut, TorqueCommand, ACS_MESSAGE_TORQUE,                                               \
    "FSW -> plant: the torque answering the state of the same (run, step)")
#define ACS_MESSAGES_CSM(M)                                                                     \
  M(ImuSample, ImuCounts, ACS_MESSAGE_IMU,                                                      \
    "plant -> FSW (csm vehicle): the CDU counts of the IMU's gimbal angles")                    \
  M(JetCommand, JetOnTimes, ACS_MESSAGE_JETS,                                                   \
    "FSW -> plant (csm vehicle): the 16 jets' on-times for the period answering the sample")
#define ACS_MESSAGES_GROUND(M)                                                                  \
  M(TargetIn, AttitudeTarget, ACS_MESSAGE_TARGET,                                               \
    "ground -> FSW: the commanded target, rates in D (the scenario plays ground)")              \
  M(Telemetry, AcsTelemetry, ACS_MESSAGE_TELEMETRY, "FSW -> ground: one per FSW step")          \
  M(CommandIn, Command, ACS_MESSAGE_COMMAND, "ground -> FSW: a ground command")                 \
  M(CommandResponse, AcsCommandResponse, ACS_MESSAGE_RESPONSE,                                  \
    "FSW -> ground: exactly one per command, at the step that applied or refused it")           \
  M(EventRecord, Event, ACS_MESSAGE_EVENT, "FSW -> ground: what happened, when, and numbers about it")
#define ACS_MESSAGES(M) ACS_MESSAGES_IDEAL(M) ACS_MESSAGES_CSM(M) ACS_MESSAGES_GROUND(M)

// clang-format on
