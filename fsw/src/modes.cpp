// The mode transition table (fsw/README.md, "Mode transitions"), written as rules and kept in
// the image one byte a rule: the state after (2 bits), the action (3) and the guard (3).
#include "acs/modes.hpp"

#include <array>

namespace acs {

namespace {

using S = ModeState;
using A = ModeAction;
using G = ModeGuard;

// clang-format off
//! One row per state, one column per event (SET_MODE STANDBY, TRACK, SAFE; SLEW_TO; target;
//! bad inputs; good inputs).
constexpr std::array<std::array<ModeRule, kModeEvents>, kModeStates> kRules{{
  {{{S::Standby, A::Hold, G::NoAttitude}, {S::Track, A::Follow, G::NoAttitudeOrTarget},
    {S::SafeCommanded, A::None, G::Never}, {S::Track, A::Slew, G::NoAttitude},
    {S::Track, A::Follow, G::Never}, {S::Safe, A::None, G::Never},
    {S::Standby, A::None, G::Never}}},
  {{{S::Standby, A::Hold, G::NoAttitude}, {S::Track, A::Follow, G::NoAttitudeOrTarget},
    {S::SafeCommanded, A::None, G::Never}, {S::Track, A::Slew, G::NoAttitude},
    {S::Track, A::Follow, G::Never}, {S::Safe, A::None, G::Never},
    {S::Track, A::None, G::Never}}},
  {{{S::Standby, A::Hold, G::NoAttitude}, {S::Track, A::Follow, G::NoAttitudeOrTarget},
    {S::SafeCommanded, A::None, G::Never}, {S::Safe, A::None, G::Always},
    {S::Safe, A::Keep, G::Never}, {S::Safe, A::None, G::Never},
    {S::Standby, A::Resume, G::Never}}},
  {{{S::Standby, A::Hold, G::NoAttitude}, {S::Track, A::Follow, G::NoAttitudeOrTarget},
    {S::SafeCommanded, A::None, G::Never}, {S::SafeCommanded, A::None, G::Always},
    {S::SafeCommanded, A::Keep, G::Never}, {S::SafeCommanded, A::None, G::Never},
    {S::SafeCommanded, A::None, G::Never}}},
}};
// clang-format on

constexpr unsigned kToBits = 2;
constexpr unsigned kActionBits = 3;

constexpr std::uint8_t packed(const ModeRule& r) {
  return static_cast<std::uint8_t>(static_cast<unsigned>(r.to) |
                                   static_cast<unsigned>(r.action) << kToBits |
                                   static_cast<unsigned>(r.refused) << (kToBits + kActionBits));
}

constexpr std::array<std::uint8_t, kModeStates * kModeEvents> pack() {
  std::array<std::uint8_t, kModeStates * kModeEvents> out{};
  for (std::size_t s = 0; s < kModeStates; ++s) {
    for (std::size_t e = 0; e < kModeEvents; ++e) {
      out[s * kModeEvents + e] = packed(kRules[s][e]);
    }
  }
  return out;
}

constexpr std::array<std::uint8_t, kModeStates* kModeEvents> kPacked = pack();

}  // namespace

ModeRule modeRule(ModeState state, ModeEvent event) {
  const unsigned b =
      kPacked[static_cast<std::size_t>(state) * kModeEvents + static_cast<std::size_t>(event)];
  return ModeRule{static_cast<ModeState>(b & ((1U << kToBits) - 1U)),
                  static_cast<ModeAction>((b >> kToBits) & ((1U << kActionBits) - 1U)),
                  static_cast<ModeGuard>(b >> (kToBits + kActionBits))};
}

}  // namespace acs
