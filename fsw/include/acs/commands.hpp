// Ground commands (fsw/README.md, "Commands"): validation and dispatch, one response per
// command. The component owns its state: it tells the dispatcher the facts that matter and
// applies the action of an accepted command at the step boundary.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "acs/controller.hpp"
#include "acs/messages.hpp"
#include "acs/modes.hpp"
#include "acs/units.hpp"

namespace acs {

struct CommandLimits {
  //! [rad/s] SLEW_TO's fastest rate: five times KALCMANU's fastest (2 °/s).
  static constexpr double kMaxSlewRate = 10.0 * kRadPerDeg;
  //! [rad/s²] SLEW_TO's largest acceleration: what the SM RCS gives about pitch and yaw
  //! (1.8 kN·m over 9.9e4 kg·m² is 1.05 °/s²), so both vehicles can fly any accepted slew.
  static constexpr double kMaxSlewAccel = 1.0 * kRadPerDeg;
  //! Answered sequence numbers remembered for DUPLICATE.
  static constexpr std::size_t kSeqWindow = 32;
};

//! What the dispatcher needs to know about the component, as of the step boundary.
struct CommandContext {
  std::uint32_t run = 0;
  std::uint64_t step = 0;                //!< the step the command is applied or refused at
  bool configured = false;               //!< configure() succeeded
  ModeState state = ModeState::Standby;  //!< the mode logic's state in force
  bool attitude_valid = false;           //!< the latest input gave a valid attitude
  bool has_target = false;               //!< a target is in force
  ControllerConfig controller{};         //!< the law's configuration in force
  bool has_jets = false;                 //!< the vehicle fires jets (csm)
};

//! What an accepted command asks of the component, already validated.
struct CommandAction {
  enum class Kind : std::uint8_t {
    None,
    SetMode,
    SlewTo,
    SetController,
    ClearCounters,
    SetJetEnable
  };
  Kind kind = Kind::None;
  ModeEvent event = ModeEvent::SetStandby;  //!< SetMode, SlewTo: its row of the mode table
  Quat q_ND = Quat::Identity();             //!< SlewTo: the target attitude, unit
  double slew_rate = 0.0;                   //!< [rad/s] SlewTo: peak rate
  double slew_accel = 0.0;                  //!< [rad/s²] SlewTo: peak acceleration
  ControllerConfig controller{};   //!< SetController: the whole new configuration of the law
  std::uint16_t jets_enabled = 0;  //!< SetJetEnable: bit j, jet j may fire
};

struct CommandResult {
  CommandResponse response{};
  CommandAction action{};  //!< Kind::None unless the response is OK
};

//! Answers each command once: DUPLICATE, UNKNOWN_OPCODE, BAD_ARGUMENT, REFUSED, then OK, the
//! first that applies. The argument ranges are the dictionary's (acs/dictionary_flight.hpp).
class CommandDispatcher {
 public:
  CommandResult dispatch(const CommandIn& command, const CommandContext& context);

  //! A new run: every sequence number is new again.
  void reset();

 private:
  bool answered(std::uint32_t seq) const;
  void remember(std::uint32_t seq);

  std::array<std::uint32_t, CommandLimits::kSeqWindow> seqs_{};  //!< a ring, oldest evicted
  std::size_t remembered_ = 0;
  std::size_t next_ = 0;
};

}  // namespace acs
