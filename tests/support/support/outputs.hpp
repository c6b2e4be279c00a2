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
//! command, then every telemetry field (the declared channels), compared exactly.
template <class Out>
const char* firstDifference(const Out& a, const Out& b) {
  using Traits = CommandTraits<decltype(a.command)>;
  const Telemetry& x = a.telemetry;
  const Telemetry& y = b.telemetry;
  const struct {
    bool same;
    const char* name;
  } fields[] = {{a.answered == b.answered, "answered"},
                {Traits::same(a.command, b.command), "command"},
#define ACS_TEST_SAME(field, ...) {x.field == y.field, "telemetry." #field},
                ACS_DICTIONARY_CHANNELS(ACS_TEST_SAME)
#undef ACS_TEST_SAME
  };
  for (const auto& f : fields) {
    if (!f.same) {
      return f.name;
    }
  }
  return nullptr;
}

}  // namespace acs::test
