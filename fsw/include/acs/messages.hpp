// Plain messages of the component's ports, in SI units; the bus maps to and from these.
#pragma once

#include <array>
#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/rcs.hpp"

namespace acs {

enum class Mode : std::uint8_t { Standby = 0, Track = 1, Safe = 2 };

//! Telemetry fault bits: what happened on this step.
namespace fault {
constexpr std::uint32_t kStateRejected = 1U << 0;   //!< non-finite, non-unit or too fast
constexpr std::uint32_t kStateMissing = 1U << 1;    //!< no fresh state this period
constexpr std::uint32_t kStateIgnored = 1U << 2;    //!< step not newer than the last accepted
constexpr std::uint32_t kTargetRejected = 1U << 3;  //!< non-finite or |q_d| < 0.5
constexpr std::uint32_t kGimbalWarning = 1U << 4;   //!< |measured pitch| > 70°
constexpr std::uint32_t kGimbalAlarm = 1U << 5;     //!< |measured pitch| > 85°
constexpr std::uint32_t kNotConfigured = 1U << 6;   //!< step() before a valid configure()
constexpr std::uint32_t kCycleSlip = 1U << 7;       //!< set by an executive, never by step()
}  // namespace fault

//! Measured state (plant -> FSW).
struct StateIn {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  double t_s = 0.0;                //!< [s]
  Quat q_NB = Quat::Identity();    //!< body to inertial
  Vec3 omega_BN_B = Vec3::Zero();  //!< [rad/s]
};

//! One IMU read (plant -> FSW, csm vehicle): the CDU counts of the three gimbal angles.
struct ImuSample {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  double t_s = 0.0;          //!< [s]
  std::int32_t oga_cnt = 0;  //!< [2⁻¹⁵ rev] outer gimbal angle, in [-16384, 16383]
  std::int32_t iga_cnt = 0;  //!< [2⁻¹⁵ rev] inner gimbal angle
  std::int32_t mga_cnt = 0;  //!< [2⁻¹⁵ rev] middle gimbal angle
  bool valid = false;        //!< false once the platform is lost (|MGA| reached 85°)
};

//! Commanded target (ground -> FSW); rates expressed in D.
struct TargetIn {
  std::uint32_t seq = 0;
  Quat q_ND = Quat::Identity();
  Vec3 omega_DN_D = Vec3::Zero();      //!< [rad/s]
  Vec3 omega_dot_DN_D = Vec3::Zero();  //!< [rad/s²]
};

//! Torque command (FSW -> plant) for the state with the same (run, step).
struct TorqueOut {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  Vec3 torque_B = Vec3::Zero();  //!< [N·m]
};

//! Jet on-times for one DAP period (FSW -> plant, csm vehicle) answering the IMU sample
//! with the same (run, step); each jet fires from the start of the period.
struct JetCommand {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  std::array<std::uint16_t, rcs::kJets> on_ticks{};  //!< [0.625 ms] A1 … D4: 0 or 23 … 160
};

//! Ground command opcodes (fsw/README.md, "Commands"); arguments in SI units.
enum class Opcode : std::uint16_t {
  Noop = 0,     //!< no arguments
  SetMode = 1,  //!< args[0]: 0 STANDBY (hold now), 1 TRACK, 2 SAFE
  SlewTo = 2,   //!< args[0..2]: 3-2-1 roll, pitch, yaw [rad]; [3] rate [rad/s]; [4] accel [rad/s²]
  SetGains = 3,        //!< args[0]: k_q, args[1]: k_w
  SetTorqueLimit = 4,  //!< args[0..2]: per-axis limit [N·m]; all zero: no limit
  ClearCounters = 5,   //!< no arguments
  SetJetEnable = 6,    //!< args[0]: the enabled jets, bit j jet j (A1 … D4)
};
constexpr int kCommandArgs = 6;

//! A ground command (ground -> FSW); the opcode is raw so that an unknown one can be answered.
struct CommandIn {
  std::uint32_t seq = 0;
  std::uint16_t opcode = 0;
  std::array<double, kCommandArgs> args{};
};

enum class CommandStatus : std::uint8_t {
  Ok = 0,
  UnknownOpcode = 1,
  BadArgument = 2,  //!< CommandResponse::argument says which
  Refused = 3,      //!< valid but not now (e.g. TRACK with no target)
  Duplicate = 4,    //!< a sequence number already answered
};
constexpr std::uint8_t kNoArgument = 0xFF;

//! Exactly one per command (FSW -> ground), at the step that applied or refused it.
struct CommandResponse {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  std::uint32_t seq = 0;
  std::uint16_t opcode = 0;
  CommandStatus status = CommandStatus::Ok;
  std::uint8_t argument = kNoArgument;  //!< index of the bad argument, or kNoArgument
};

//! Event severities, as F´ grades them.
enum class Severity : std::uint8_t {
  Diagnostic = 0,
  ActivityLo = 1,
  ActivityHi = 2,
  WarningLo = 3,
  WarningHi = 4,
  Fatal = 5,
};
constexpr int kEventValues = 4;

//! One event (FSW -> ground): what happened, when, and up to four numbers about it.
struct EventRecord {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  std::uint16_t id = 0;  //!< fsw/README.md, "Events"
  Severity severity = Severity::Diagnostic;
  std::array<double, kEventValues> values{};
};

struct Telemetry {
  std::uint32_t run = 0;
  std::uint64_t step = 0;
  Mode mode = Mode::Standby;
  std::uint32_t faults = 0;            //!< fault:: bits of this step
  Vec3 attitude_error = Vec3::Zero();  //!< [rad] e_q of the configured error kind
  Vec3 rate_error = Vec3::Zero();      //!< [rad/s] e_omega, in B
  double error_angle = 0.0;            //!< [rad] geodesic |q ⊖ q_d| to the reference
  Vec3 torque_B = Vec3::Zero();        //!< [N·m] commanded (csm: the jets' period average)
  std::uint32_t rejected_states = 0;   //!< invalid or not-newer states
  std::uint32_t rejected_targets = 0;
  std::uint32_t stale_steps = 0;        //!< periods without a fresh state
  Vec3 omega_est_B = Vec3::Zero();      //!< [rad/s] the rate the law used (csm: estimated)
  std::uint16_t jets_on = 0;            //!< jets firing this period (csm)
  std::uint32_t jet_firings = 0;        //!< jet starts since reset (csm)
  std::uint32_t commands_accepted = 0;  //!< ground commands answered OK
  std::uint32_t commands_rejected = 0;  //!< ground commands answered otherwise
  std::uint8_t law_valid = 0;           //!< 1: the law ran on this step; 0: its fields are zero
};

}  // namespace acs
