// What the flight code needs of the operations dictionary (acs/dictionary_table.hpp): each
// command's argument count and ranges, each event's severity and throttling, as constexpr
// tables with no string in them. The dispatcher validates with these ranges and the event
// log stamps these severities; the ground's names and meanings are expanded from the same
// rows into acs/dictionary.hpp (acs_dictionary_text), so what the ground reads is what flies.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "acs/commands.hpp"
#include "acs/controller.hpp"
#include "acs/dictionary_table.hpp"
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

// ---- The ranges the declaration names ------------------------------------------------------

inline constexpr Range kModeRange{0.0, 2.0, false, true};
inline constexpr Range kAngle{-kPi, kPi, false, false};
inline constexpr Range kPitch{-kPi / 2.0, kPi / 2.0, false, false};
inline constexpr Range kSlewRate{0.0, CommandLimits::kMaxSlewRate, true, false};
inline constexpr Range kSlewAccel{0.0, CommandLimits::kMaxSlewAccel, true, false};
inline constexpr Range kGain{0.0, kMaxGain, true, false};
inline constexpr Range kTorqueLimit{0.0, kUnbounded, true, false};
inline constexpr Range kJetMaskRange{0.0, 65535.0, false, true};  //!< one bit per jet

// ---- Commands -------------------------------------------------------------------------------

//! How many rows a list expands to (the arguments of a command).
template <class... Row>
constexpr std::size_t countOf(const Row&... /*rows*/) {
  return sizeof...(Row);
}

struct CommandSpec {
  Opcode opcode;
  std::size_t arg_count;                          //!< the arguments after these must be zero
  std::array<const Range*, kCommandArgs> ranges;  //!< the first arg_count: one of those above
  bool all_zero_valid;  //!< all-zero arguments are valid outside the ranges
};

#define ACS_FLIGHT_ARGUMENT(name, unit, range, enumeration, meaning) &range
#define ACS_FLIGHT_COMMAND(opcode, name, meaning, refused_when, all_zero, args) \
  CommandSpec{Opcode::opcode,                                                   \
              countOf(ACS_DICTIONARY_ROWS args),                                \
              {{ACS_DICTIONARY_ROWS args}},                                     \
              static_cast<bool>(all_zero)},
inline constexpr std::array<CommandSpec,
                            0 ACS_DICTIONARY_COMMANDS(ACS_DICTIONARY_ONE, ACS_DICTIONARY_SKIP)>
    kCommandSpecs{{ACS_DICTIONARY_COMMANDS(ACS_FLIGHT_COMMAND, ACS_FLIGHT_ARGUMENT)}};
#undef ACS_FLIGHT_COMMAND
#undef ACS_FLIGHT_ARGUMENT

//! True for the enumerators of Opcode. No default: an opcode added to the enum breaks the
//! build here (-Wswitch) until it is listed, then the static_assert below until it has a
//! row in the declaration.
constexpr bool isOpcode(std::uint16_t raw) {
  switch (static_cast<Opcode>(raw)) {
    case Opcode::Noop:
    case Opcode::SetMode:
    case Opcode::SlewTo:
    case Opcode::SetGains:
    case Opcode::SetTorqueLimit:
    case Opcode::ClearCounters:
    case Opcode::SetJetEnable:
      return true;
  }
  return false;
}

// ---- Events ---------------------------------------------------------------------------------

struct EventSpec {
  EventId id;
  Severity severity;
  bool throttled;
};

#define ACS_FLIGHT_EVENT(id, name, severity, throttled, meaning, values) \
  EventSpec{EventId::id, Severity::severity, throttled},
inline constexpr std::array<EventSpec,
                            0 ACS_DICTIONARY_EVENTS(ACS_DICTIONARY_ONE, ACS_DICTIONARY_SKIP)>
    kEventSpecs{{ACS_DICTIONARY_EVENTS(ACS_FLIGHT_EVENT, ACS_DICTIONARY_SKIP)}};
#undef ACS_FLIGHT_EVENT

constexpr Severity severityOf(EventId id) {
  return kEventSpecs[static_cast<std::size_t>(id)].severity;
}

// ---- One row per opcode and per event id, in order ------------------------------------------

constexpr bool commandsInOrder() {
  for (std::size_t i = 0; i < kCommandSpecs.size(); ++i) {
    if (static_cast<std::size_t>(kCommandSpecs[i].opcode) != i ||
        kCommandSpecs[i].arg_count > static_cast<std::size_t>(kCommandArgs)) {
      return false;
    }
  }
  return true;
}

constexpr bool commandsCoverOpcodes() {
  for (std::uint32_t raw = 0; raw <= 0xFFFFU; ++raw) {
    if (isOpcode(static_cast<std::uint16_t>(raw)) != (raw < kCommandSpecs.size())) {
      return false;
    }
  }
  return true;
}

constexpr bool eventsInOrder() {
  for (std::size_t i = 0; i < kEventSpecs.size(); ++i) {
    if (static_cast<std::size_t>(kEventSpecs[i].id) != i) {
      return false;
    }
  }
  return true;
}

static_assert(commandsInOrder(), "commands: row i must be opcode i");
static_assert(commandsCoverOpcodes(), "an Opcode without a command row, or the reverse");
static_assert(kEventSpecs.size() == static_cast<std::size_t>(EventId::Count),
              "an EventId without an event row, or the reverse");
static_assert(eventsInOrder(), "events: row i must be event id i");

}  // namespace acs::dictionary
