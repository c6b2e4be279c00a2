// The fields of the plant's run handshake (acs/run_config, acs/run_status and acs/run_end),
// declared once (ICD.md, "Run configuration: fields"): one row per wire field, in wire order,
// naming the member of bus::RunConfig, bus::RunStatus or bus::RunEnd it carries. The IDL type
// follows from that member's C++ type (an enum: octet); the IDL, the wire mapping, the digest
// and the ICD's tables are expanded from these rows, as the flight's messages are from
// acs/message_table.hpp.
//
//   rows(R)  R(wire field, member, unit, meaning)
#pragma once

// clang-format off

//! Everything after the run number: what the digest covers, in this order.
#define ACS_RUN_CONFIG_SETTINGS(R)                                                              \
  R(vehicle, vehicle, "", "0 ideal, 1 csm: must be the FSW's")                                  \
  R(fsw_defaults, fsw_defaults, "",                                                             \
    "true: fly the FSW's own controller, reference and platform settings (free flight); the "   \
    "fields from error to jet_law are then not the run's")                                      \
  R(error, component.controller.error, "", "0 euler, 1 manifold, 2 gimbal (csm only)")         \
  R(amgb_refresh, component.controller.amgb_refresh, "",                                        \
    "gimbal: AMGB evaluated again 0 once a second (the AGC's), 1 every period")                 \
  R(feedback_linearization, component.controller.feedback_linearization, "",                    \
    "gyroscopic cancellation and feedforward on")                                               \
  R(design_inertia, component.controller.design_inertia, "", "0 simplified, 1 full")            \
  R(gains, component.controller.gains, "", "0 scalar (K = k·I), 1 inertia (K = k·J_m)")        \
  R(k_q, component.controller.k_q, "N·m/rad (scalar) or 1/s² (inertia)",                        \
    "the PD attitude gain, in (0, 1e12]")                                                       \
  R(k_w, component.controller.k_w, "N·m·s/rad (scalar) or 1/s (inertia)",                       \
    "the PD rate gain, in (0, 1e12]")                                                           \
  R(torque_limited, component.controller.torque_limited, "", "whether torque_limit_B applies")  \
  R(torque_limit_B, component.controller.torque_limit_B, "N·m", "the per-axis torque limit in B") \
  R(reference, component.reference.kind, "", "0 step, 1 slew")                                  \
  R(slew_profile, component.reference.profile, "", "0 quintic, 1 trapezoid")                    \
  R(slew_rate_max, component.reference.slew_rate_max, "rad/s", "the slew's rate limit")         \
  R(slew_accel_max, component.reference.slew_accel_max, "rad/s²",                               \
    "the slew's acceleration limit")                                                            \
  R(q_NP, component.csm.q_NP, "",                                                               \
    "csm: the IMU platform's alignment, platform → inertial (Hamilton, scalar first)")          \
  R(jet_law, component.csm.jet_law, "",                                                         \
    "csm: 0 pd, 1 phase-plane (deadband ±0.5°), 2 phase-plane-wide (±5°); the ideal: 0")        \
  R(rate_hz, rate_hz, "Hz",                                                                     \
    "the control rate, (0, 10000]; the csm's is 10; a real-time FSW paces its executive at it") \
  R(last_step, last_step, "step", "N: the run is steps 0 … N; answering N completes it")        \
  R(script_commands, script_commands, "", "the number of commands of the plant's script")       \
  R(script_digest, script_digest, "",                                                           \
    "FNV-1a 64 of the script: each command's step (u64), seq (u32), opcode (u16) and six "      \
    "arguments (doubles), little-endian")

#define ACS_RUN_CONFIG_FIELDS(R)                                                                \
  R(run, run, "", "the run it is for (not in the digest)")                                      \
  ACS_RUN_CONFIG_SETTINGS(R)

#define ACS_RUN_STATUS_FIELDS(R)                                                                \
  R(run, run, "", "the run it answers")                                                         \
  R(config_digest, config_digest, "", "ACCEPTED: the digest of the configuration flown; else 0") \
  R(status, verdict, "",                                                                        \
    "0 ACCEPTED, 1 REFUSED (a configuration the FSW cannot fly), 2 BUSY (another plant is "     \
    "served), 3 SECOND_FSW (another FSW is on the domain), 4 ABANDONED (the FSW gave the run up)") \
  R(reason, reason, "", "why, in at most kReasonBytes (240) bytes; empty when accepted")

#define ACS_RUN_END_FIELDS(R)                                                                   \
  R(run, run, "", "the run last declared")                                                      \
  R(last_step, last_step, "step", "the step of its last state written; 0: none")                \
  R(config_digest, config_digest, "", "that run's configuration digest")

// clang-format on
