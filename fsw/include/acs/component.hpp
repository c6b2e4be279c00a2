// The attitude-control component (fsw/README.md, "The component"): configure once, step()
// once per period. One class template for every vehicle: the vehicle brings its sensor (what
// a sample is and how it becomes the attitude and rate the law uses) and its actuator (what the
// torque demand becomes); validation of the rest, modes, the reference, the law, counters and
// telemetry are the component's, the same for all. All state lives in the object; no heap, no
// exceptions, no I/O, no clock.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "acs/commands.hpp"
#include "acs/controller.hpp"
#include "acs/events.hpp"
#include "acs/messages.hpp"
#include "acs/reference.hpp"
#include "acs/units.hpp"

namespace acs {

struct ComponentConfig {
  ControllerConfig controller{};
  ReferenceConfig reference{};
};

enum class Status : std::uint8_t { Ok, InvalidController, InvalidReference };

//! Thresholds of the component contract (fsw/README.md, "Validation and modes").
struct ComponentLimits {
  static constexpr double kQuatNormTolerance = 1e-3;
  static constexpr double kMaxRate = 10.0;  //!< [rad/s]
  static constexpr double kMinTargetNorm = 0.5;
  static constexpr double kMaxTargetAccel = 10.0;   //!< [rad/s²] bound on omega_dot_d
  static constexpr std::uint32_t kBadToSafe = 5;    //!< consecutive invalid or missing samples
  static constexpr std::uint32_t kGoodToTrack = 3;  //!< consecutive valid samples to leave SAFE
  static constexpr double kGimbalWarningAngle = 70.0 * kRadPerDeg;  //!< [rad] |pitch| or |MGA|
  static constexpr double kGimbalAlarmAngle = 85.0 * kRadPerDeg;    //!< [rad]
  static constexpr std::size_t kCommandsPerStep = 8;  //!< ground commands applied per step
};

//! What one sample tells the law: the attitude and rate it acts on, and when.
struct Estimate {
  std::uint64_t step = 0;
  double t_s = 0.0;                //!< [s]
  Quat q_NB = Quat::Identity();    //!< body to inertial
  Vec3 omega_BN_B = Vec3::Zero();  //!< [rad/s]
  double gimbal_rad = 0.0;  //!< [rad] the measured angle that must stay off ±90° (pitch, MGA)
};

//! How a sample was taken this step.
enum class Input : std::uint8_t {
  Valid,
  Invalid,  //!< rejected by the vehicle's checks, counted
  Missing,  //!< none arrived this period
  Ignored,  //!< its step is not newer than the last accepted one: not answered
};

//! One step's result: the command for the sample of the same (run, step), telemetry, and the
//! responses to the ground commands applied at this step.
template <class Command>
struct StepOut {
  bool answered = false;  //!< false when the sample was ignored or absent: publish no command
  Command command{};
  Telemetry telemetry{};
  std::array<CommandResponse, ComponentLimits::kCommandsPerStep> responses{};
  std::size_t response_count = 0;
};

//! The study's vehicle: the plant's state measured perfectly, a continuous torque out, 50 Hz.
class IdealVehicle {
 public:
  using Sample = StateIn;
  using Command = TorqueOut;

  void configure(const ComponentConfig&) {}
  void reset() {}

  //! Checks a state (finite, unit quaternion within tolerance, rate bounded) and, if valid,
  //! makes it the estimate, renormalized; otherwise says why.
  std::optional<StateRejectReason> accept(const StateIn& state, Estimate& estimate) const;

  Command actuate(const Vec3& torque_B) const;
  Command off() const { return actuate(Vec3::Zero()); }
  //! A bad or missing state holds the last torque until SAFE takes over.
  Command hold(const Command& last) const { return last; }
  //! SAFE damps the last valid rate, whatever this step brought (off before any).
  bool dampsInSafe(Input) const { return true; }
  Vec3 torqueOf(const Command& command) const { return command.torque_B; }
  void countFirings(const Command&, Telemetry&) const {}
};

template <class Vehicle>
class Component {
 public:
  using Sample = typename Vehicle::Sample;
  using Command = typename Vehicle::Command;
  using Out = StepOut<Command>;

  //! Validates and applies the configuration, then resets; on error keeps the old one.
  Status configure(const ComponentConfig& config);

  //! One period. sample == nullptr: none arrived. newTarget: a target just received.
  //! commands: up to kCommandsPerStep ground commands, applied first, each answered once.
  Out step(const Sample* sample, const TargetIn* newTarget, const CommandIn* commands = nullptr,
           std::size_t command_count = 0);

  //! The events raised since the last drain, oldest first (fsw/README.md, "Events").
  DrainResult drainEvents(EventBatch& out) { return events_.drain(out); }

  //! Back to the just-configured state (a new run).
  void reset();

  Mode mode() const { return mode_; }
  const ComponentConfig& config() const { return config_; }

 private:
  Input accept(const Sample* sample);
  void acceptTarget(const TargetIn& target);
  void apply(const CommandIn& command, Out& out);
  void applyAction(const CommandAction& action);
  void updateMode(Input input);
  void setMode(Mode mode, ModeCause cause);
  void actuate(Input input);
  //! The law on a valid sample, kept out of actuate() so that SAFE's temporaries are not on
  //! the deepest stack path.
  [[gnu::noinline]] void track();
  void raiseGimbalEdges(std::uint32_t previous_faults);

  ComponentConfig config_{};  //!< as configured; a new run starts from it
  bool configured_ = false;
  Vehicle vehicle_{};
  AttitudeController controller_{};  //!< the law in force (ground may change its gains)
  ReferenceGenerator reference_{};
  CommandDispatcher dispatcher_{};
  EventLog events_{};

  Mode mode_ = Mode::Standby;
  Mode nominal_ = Mode::Standby;  //!< the mode out of SAFE: TRACK with a target, else STANDBY
  bool safe_commanded_ = false;   //!< ground's SAFE holds until ground leaves it
  bool has_estimate_ = false;     //!< a valid sample was accepted since reset
  bool has_target_ = false;
  bool attitude_valid_ = false;     //!< the latest sample was valid
  Estimate estimate_{};             //!< from the last valid sample
  Quat q_hold_ = Quat::Identity();  //!< STANDBY: the attitude held
  std::uint32_t bad_in_row_ = 0;
  std::uint32_t good_in_row_ = 0;
  std::uint64_t safe_since_step_ = 0;
  bool imu_lost_raised_ = false;
  Command command_{};
  Telemetry telemetry_{};
};

extern template class Component<IdealVehicle>;

//! The study's component.
using AttitudeControlComponent = Component<IdealVehicle>;

}  // namespace acs
