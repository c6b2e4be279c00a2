// The component's outputs for tests, whatever the vehicle: what a valid command is, how two
// outputs compare field by field, and the names of modes and fault bits for messages.
#pragma once

#include <cstdint>

#include "acs/component.hpp"
#include "acs/messages.hpp"
#include "acs/rcs.hpp"

namespace acs::test {

//! What every command must satisfy, and equality of two commands (one per vehicle).
template <class Command>
struct CommandTraits;

template <>
struct CommandTraits<TorqueOut> {
  static bool valid(const TorqueOut& c) { return c.torque_B.allFinite(); }
  //! The telemetry reports the command's torque exactly.
  static bool reported(const TorqueOut& c, const Telemetry& t) { return t.torque_B == c.torque_B; }
  static bool same(const TorqueOut& a, const TorqueOut& b) {
    return a.run == b.run && a.step == b.step && a.torque_B == b.torque_B;
  }
  static constexpr const char* kRule = "a finite torque, the telemetry's torque_B";
};

template <>
struct CommandTraits<JetCommand> {
  //! Each on-time is 0 or a firing the jets can make (kMinOnTicks to a whole period).
  static bool valid(const JetCommand& c) {
    for (const std::uint16_t ticks : c.on_ticks) {
      if (ticks != 0 && (ticks < rcs::kMinOnTicks || ticks > rcs::kTicksPerPeriod)) {
        return false;
      }
    }
    return true;
  }
  //! The telemetry's torque (the jets' period average) is finite.
  static bool reported(const JetCommand&, const Telemetry& t) { return t.torque_B.allFinite(); }
  static bool same(const JetCommand& a, const JetCommand& b) {
    return a.run == b.run && a.step == b.step && a.on_ticks == b.on_ticks;
  }
  static constexpr const char* kRule =
      "on-times of 0 or 23 to 160 ticks, a finite telemetry torque_B";
};

inline const char* modeName(Mode m) {
  switch (m) {
    case Mode::Standby:
      return "STANDBY";
    case Mode::Track:
      return "TRACK";
    case Mode::Safe:
      return "SAFE";
  }
  return "(not a mode)";
}

//! The name of one fault:: bit.
inline const char* faultName(std::uint32_t bit) {
  switch (bit) {
    case fault::kStateRejected:
      return "state-rejected";
    case fault::kStateMissing:
      return "state-missing";
    case fault::kStateIgnored:
      return "state-ignored";
    case fault::kTargetRejected:
      return "target-rejected";
    case fault::kGimbalWarning:
      return "gimbal-warning";
    case fault::kGimbalAlarm:
      return "gimbal-alarm";
    case fault::kNotConfigured:
      return "not-configured";
    case fault::kCycleSlip:
      return "cycle-slip";
    default:
      return "unknown-bit";
  }
}

//! The first field in which two outputs differ (nullptr when none does): answered, the
//! command, then every telemetry field, compared exactly.
template <class Out>
const char* firstDifference(const Out& a, const Out& b) {
  using Traits = CommandTraits<decltype(a.command)>;
  const Telemetry& x = a.telemetry;
  const Telemetry& y = b.telemetry;
  const struct {
    bool same;
    const char* name;
  } fields[] = {
      {a.answered == b.answered, "answered"},
      {Traits::same(a.command, b.command), "command"},
      {x.run == y.run, "telemetry.run"},
      {x.step == y.step, "telemetry.step"},
      {x.mode == y.mode, "telemetry.mode"},
      {x.faults == y.faults, "telemetry.faults"},
      {x.attitude_error == y.attitude_error, "telemetry.attitude_error"},
      {x.rate_error == y.rate_error, "telemetry.rate_error"},
      {x.error_angle == y.error_angle, "telemetry.error_angle"},
      {x.torque_B == y.torque_B, "telemetry.torque_B"},
      {x.rejected_states == y.rejected_states, "telemetry.rejected_states"},
      {x.rejected_targets == y.rejected_targets, "telemetry.rejected_targets"},
      {x.stale_steps == y.stale_steps, "telemetry.stale_steps"},
      {x.omega_est_B == y.omega_est_B, "telemetry.omega_est_B"},
      {x.jets_on == y.jets_on, "telemetry.jets_on"},
      {x.jet_firings == y.jet_firings, "telemetry.jet_firings"},
      {x.commands_accepted == y.commands_accepted, "telemetry.commands_accepted"},
      {x.commands_rejected == y.commands_rejected, "telemetry.commands_rejected"},
      {x.law_valid == y.law_valid, "telemetry.law_valid"},
  };
  for (const auto& f : fields) {
    if (!f.same) {
      return f.name;
    }
  }
  return nullptr;
}

}  // namespace acs::test
