// The operations dictionary with its words, for the ground (fsw/README.md, "Dictionary"):
// every command with its arguments, every telemetry channel, every event and the
// enumerations they name, each with its name and meaning, as constexpr tables expanded from
// the declaration (acs/dictionary_table.hpp). Host-only (library acs_dictionary_text): the
// flight library carries none of these strings, only the ranges and severities of
// acs/dictionary_flight.hpp, expanded from the same rows.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "acs/component.hpp"
#include "acs/dictionary_flight.hpp"
#include "acs/modes.hpp"

namespace acs::dictionary {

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

// ---- The tables, expanded from the declaration ----------------------------------------------

#define ACS_TEXT_VALUE(enumeration, value, name, meaning) \
  NamedValue{enumeration, static_cast<std::uint32_t>(value), name, meaning},
//! Every named value, one enumeration after the other.
inline constexpr std::array<NamedValue, 0 ACS_DICTIONARY_VALUES(ACS_DICTIONARY_ONE)> kNamedValues{
    {ACS_DICTIONARY_VALUES(ACS_TEXT_VALUE)}};
#undef ACS_TEXT_VALUE

#define ACS_TEXT_ARGUMENT(name, unit, range, enumeration, meaning) \
  ArgumentInfo { name, unit, range, enumeration, meaning }
#define ACS_TEXT_COMMAND(opcode, name, meaning, refused_when, all_zero, args) \
  CommandInfo{Opcode::opcode,                                                 \
              name,                                                           \
              meaning,                                                        \
              refused_when,                                                   \
              countOf(ACS_DICTIONARY_ROWS args),                              \
              {{ACS_DICTIONARY_ROWS args}},                                   \
              all_zero},
inline constexpr std::array<CommandInfo, kCommandSpecs.size()> kCommands{
    {ACS_DICTIONARY_COMMANDS(ACS_TEXT_COMMAND, ACS_TEXT_ARGUMENT)}};
#undef ACS_TEXT_COMMAND
#undef ACS_TEXT_ARGUMENT

//! A channel's type as the dictionary names it, from its C++ type.
template <class T>
constexpr const char* channelType() {
  if constexpr (std::is_same_v<T, Vec3>) {
    return "vec3";
  } else if constexpr (std::is_same_v<T, double>) {
    return "f64";
  } else {
    static_assert(std::is_unsigned_v<T> || std::is_enum_v<T>, "a channel is unsigned");
    constexpr std::size_t kBytes = sizeof(T);
    return kBytes == 1 ? "u8" : kBytes == 2 ? "u16" : kBytes == 4 ? "u32" : "u64";
  }
}

#define ACS_TEXT_CHANNEL(field, type, init, unit, enumeration, meaning) \
  ChannelInfo{#field, channelType<type>(), unit, enumeration, meaning},
inline constexpr std::array<ChannelInfo, 0 ACS_DICTIONARY_CHANNELS(ACS_DICTIONARY_ONE)> kChannels{
    {ACS_DICTIONARY_CHANNELS(ACS_TEXT_CHANNEL)}};
#undef ACS_TEXT_CHANNEL

#define ACS_TEXT_EVENT_VALUE(name, unit, enumeration, meaning) \
  ValueInfo { name, unit, enumeration, meaning }
#define ACS_TEXT_EVENT(id, name, severity, throttled, meaning, values) \
  EventInfo{EventId::id, name,    Severity::severity,                  \
            throttled,   meaning, {{ACS_DICTIONARY_ROWS values}}},
inline constexpr std::array<EventInfo, kEventSpecs.size()> kEvents{
    {ACS_DICTIONARY_EVENTS(ACS_TEXT_EVENT, ACS_TEXT_EVENT_VALUE)}};
#undef ACS_TEXT_EVENT
#undef ACS_TEXT_EVENT_VALUE

//! The name of `value` in `enumeration`, or nullptr (for host tools: a linear search).
inline const char* nameOf(const char* enumeration, std::uint32_t value) {
  for (const NamedValue& v : kNamedValues) {
    if (std::strcmp(v.enumeration, enumeration) == 0 && v.value == value) {
      return v.name;
    }
  }
  return nullptr;
}

constexpr const EventInfo& eventInfo(EventId id) { return kEvents[static_cast<std::size_t>(id)]; }

// ---- The mode transition table's words (acs/modes.hpp), by enumerator -------------------------

inline constexpr std::array<const char*, kModeStates> kModeStateNames{"STANDBY", "TRACK", "SAFE",
                                                                      "SAFE commanded"};
static_assert(ComponentLimits::kBadToSafe == 5 && ComponentLimits::kGoodToTrack == 3,
              "the input events' names give the thresholds");
inline constexpr std::array<const char*, kModeEvents> kModeEventNames{
    "SET_MODE STANDBY", "SET_MODE TRACK", "SET_MODE SAFE", "SLEW_TO", "target", "5 bad", "3 good"};
//! What each ModeAction does; "" for none.
inline constexpr std::array<const char*, 6> kModeActionMeanings{
    "",
    "the target dropped, the attitude now held",
    "a slew from the attitude now becomes the target",
    "the target in force is followed",
    "the target kept for the mode out of SAFE",
    "TRACK instead when a target is in force"};
//! When a command is refused, by ModeGuard (whose values are bits: indexed by value).
inline constexpr std::array<const char*, 5> kModeGuardTexts{
    "never", "no valid attitude now", "", "no valid attitude now, or no target in force", "always"};

}  // namespace acs::dictionary
