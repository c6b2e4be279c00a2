// The component's event log (fsw/README.md, "Events"): fixed-size records in a ring inside
// the object, a bounded number per step, streaks of rejections throttled, drained oldest first.
// The dictionary gives each id its severity (acs/dictionary_flight.hpp) and, for the ground,
// the meaning of its values (acs/dictionary.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "acs/messages.hpp"

namespace acs {

//! Event ids, in the order of the dictionary's event table.
enum class EventId : std::uint16_t {
  ModeChanged = 0,
  SafeEntered = 1,
  SafeExited = 2,
  StateRejected = 3,   //!< throttled (Streak::State)
  TargetRejected = 4,  //!< throttled (Streak::Target)
  GimbalWarningOn = 5,
  GimbalWarningOff = 6,
  GimbalAlarmOn = 7,
  GimbalAlarmOff = 8,
  ImuLost = 9,
  CommandAccepted = 10,
  CommandRejected = 11,
  EventsLost = 12,   //!< written by drain(), never raised
  JetFailedOn = 13,  //!< csm: the FDIR took a failed-on jet out
  Count              //!< not an id: how many there are
};

//! Why a state (ideal vehicle) or an IMU sample (csm) was rejected: StateRejected value 2.
enum class StateRejectReason : std::uint8_t {
  NonFinite = 0,
  NotUnit = 1,          //!< |‖q‖ − 1| above the tolerance
  TooFast = 2,          //!< |ω| above the limit
  NotNewer = 3,         //!< step not newer than the last accepted one
  ImuInvalid = 4,       //!< the sample says the platform is lost
  CountOutOfRange = 5,  //!< a CDU count no CDU can report
};

//! Why a target was rejected: TargetRejected value 2.
enum class TargetRejectReason : std::uint8_t {
  NonFinite = 0,
  TooSmall = 1,      //!< ‖q_d‖ below the minimum
  TooFast = 2,       //!< |ω_d| above the limit
  AccelTooHigh = 3,  //!< |ω̇_d| above the limit
};

//! What changed the mode: the inputs (automatic) or a ground command.
enum class ModeCause : std::uint8_t { Inputs = 0, Command = 1 };

//! The rejection streaks that are throttled.
enum class Streak : std::uint8_t { State = 0, Target = 1, Count };

struct EventLimits {
  static constexpr std::size_t kRingSize = 64;         //!< records kept until drained
  static constexpr std::size_t kPerStep = 16;          //!< records one step may raise
  static constexpr std::uint32_t kThrottleEvery = 50;  //!< a streak reports each N-th one
};

using EventValues = std::array<double, kEventValues>;

//! What drain() wrote.
struct DrainResult {
  std::size_t count = 0;          //!< records written, the EventsLost notice included
  std::uint32_t overwritten = 0;  //!< records the ring overwrote before a drain
  std::uint32_t dropped = 0;      //!< records refused by the per-step bound
};

//! Room for a whole drain: the ring and the loss notice.
using EventBatch = std::array<EventRecord, EventLimits::kRingSize + 1>;

class EventLog {
 public:
  //! Opens a step: what follows is stamped (run, step) and the per-step budget starts anew.
  void beginStep(std::uint32_t run, std::uint64_t step);

  //! Records an event of this step; false, counted and dropped when the budget is spent.
  //! A full ring overwrites its oldest record (counted too): the newest matter most.
  bool raise(EventId id, const EventValues& values);

  //! One more rejection in a streak: the first is raised, then every kThrottleEvery-th,
  //! each with the count so far; reason and detail are values 2 and 3.
  void rejected(Streak streak, double reason, double detail);

  //! An accepted input ends the streak; raises its final count if some went unreported.
  void accepted(Streak streak);

  //! Writes the records raised since the last drain, oldest first; when any were lost
  //! since then, one EventsLost record after them says how many.
  DrainResult drain(EventBatch& out);

  //! A new run: streaks are forgotten; records not yet drained stay for the node.
  void reset();

  std::size_t pending() const { return count_; }

 private:
  struct StreakState {
    std::uint32_t count = 0;       //!< rejections in the streak so far
    std::uint32_t unreported = 0;  //!< since the last raised one
    double reason = 0.0;           //!< of the latest rejection
    double detail = 0.0;
  };

  void raiseStreak(Streak streak, bool ended);

  std::array<EventRecord, EventLimits::kRingSize> ring_{};
  std::size_t head_ = 0;   //!< oldest pending record
  std::size_t count_ = 0;  //!< pending records
  std::uint32_t run_ = 0;
  std::uint64_t step_ = 0;
  std::size_t raised_in_step_ = 0;
  std::uint32_t overwritten_ = 0;
  std::uint32_t dropped_ = 0;
  std::array<StreakState, static_cast<std::size_t>(Streak::Count)> streaks_{};
};

//! CommandAccepted for OK, CommandRejected for any other status.
void raiseCommandEvent(EventLog& log, const CommandResponse& response);

//! The edges of the gimbal flags between two steps' fault bits: warning on before alarm on,
//! alarm off before warning off. pitch_rad is the measured pitch (csm: MGA) now.
void raiseGimbalEdges(EventLog& log, std::uint32_t previous_faults, std::uint32_t faults,
                      double pitch_rad);

//! A mode change and its facts.
struct ModeTransition {
  Mode from = Mode::Standby;
  Mode to = Mode::Standby;
  ModeCause cause = ModeCause::Inputs;
  std::uint32_t bad_in_row = 0;     //!< consecutive invalid or missing inputs (entering SAFE)
  bool has_attitude = false;        //!< a valid rate to damp (entering SAFE)
  std::uint64_t steps_in_safe = 0;  //!< (leaving SAFE)
};

//! ModeChanged, then SafeEntered or SafeExited when SAFE is involved; nothing if from == to.
void raiseModeChange(EventLog& log, const ModeTransition& transition);

}  // namespace acs
