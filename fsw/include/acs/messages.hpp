// Plain messages of the component's ports, in SI units; the bus maps to and from these. Their
// fields are the rows of acs/message_table.hpp, expanded here into structs.
#pragma once

#include <array>
#include <cstdint>

#include "acs/eigen.hpp"
#include "acs/message_table.hpp"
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
using CommandArgs = std::array<double, kCommandArgs>;

enum class CommandStatus : std::uint8_t {
  Ok = 0,
  UnknownOpcode = 1,
  BadArgument = 2,  //!< CommandResponse::argument says which
  Refused = 3,      //!< valid but not now (e.g. TRACK with no target)
  Duplicate = 4,    //!< a sequence number already answered
};
constexpr std::uint8_t kNoArgument = 0xFF;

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
using EventValues = std::array<double, kEventValues>;

//! Jet on-times for one DAP period [0.625 ms ticks], A1 … D4.
using JetTicks = std::array<std::uint16_t, rcs::kJets>;

// ---- The messages, one struct per message of acs/message_table.hpp ----------------------------

#define ACS_MESSAGE_MEMBER(field, type, init, unit, enumeration, meaning) type field = init;
#define ACS_MESSAGE_STRUCT(fsw, idl, rows, about) \
  struct fsw {                                    \
    rows(ACS_MESSAGE_MEMBER, ACS_DICTIONARY_SKIP) \
  };
ACS_MESSAGES(ACS_MESSAGE_STRUCT)
#undef ACS_MESSAGE_STRUCT
#undef ACS_MESSAGE_MEMBER

}  // namespace acs
