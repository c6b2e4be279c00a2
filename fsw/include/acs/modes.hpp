// The mode transition table (fsw/README.md, "Mode transitions"): for each state of the mode
// logic and each event, the state after it, what the component does, and when a command event
// is refused. The component's mode logic and the command dispatcher's mode refusals read this
// table and nothing else; acs-dictionary prints it for the README (the words are the ground's).
#pragma once

#include <cstddef>
#include <cstdint>

#include "acs/messages.hpp"

namespace acs {

//! The mode logic's states: the modes, SAFE split by who entered it (only a command leaves a
//! commanded SAFE). The first three are the Mode values.
enum class ModeState : std::uint8_t { Standby, Track, Safe, SafeCommanded };

//! The events, in the order of the table's columns. The first three are SET_MODE's argument.
enum class ModeEvent : std::uint8_t {
  SetStandby,  //!< SET_MODE STANDBY, accepted
  SetTrack,    //!< SET_MODE TRACK, accepted
  SetSafe,     //!< SET_MODE SAFE, accepted
  SlewTo,      //!< SLEW_TO, accepted
  Target,      //!< a target in force at the end of a step (one just accepted, or kept)
  BadInputs,   //!< ComponentLimits::kBadToSafe invalid or missing samples in a row
  GoodInputs,  //!< ComponentLimits::kGoodToTrack valid samples in a row
};

enum class ModeAction : std::uint8_t {
  None,
  Hold,    //!< the target dropped, the attitude now held
  Slew,    //!< the command's slew from the attitude now becomes the target
  Follow,  //!< the target in force is followed
  Keep,    //!< the target is kept for the mode out of SAFE
  Resume,  //!< TRACK instead of STANDBY when a target is in force
};

//! When a command event is refused (the component must also be configured): the bits of what
//! it needs (kNeedsAttitude, kNeedsTarget, or one it never has).
enum class ModeGuard : std::uint8_t {
  Never = 0,
  NoAttitude = 1,          //!< no valid attitude now
  NoAttitudeOrTarget = 3,  //!< no valid attitude now, or no target in force
  Always = 4,              //!< refused in this state: the state stays
};
inline constexpr unsigned kNeedsAttitude = 1;
inline constexpr unsigned kNeedsTarget = 2;

struct ModeRule {
  ModeState to;
  ModeAction action;
  ModeGuard refused;
};

inline constexpr std::size_t kModeStates = 4;
inline constexpr std::size_t kModeEvents = 7;

//! The table's rule (fsw/src/modes.cpp holds the table, one byte a rule).
ModeRule modeRule(ModeState state, ModeEvent event);

//! The mode a state is in: a commanded SAFE is SAFE.
constexpr Mode modeOf(ModeState state) {
  return state == ModeState::SafeCommanded ? Mode::Safe : static_cast<Mode>(state);
}

}  // namespace acs
