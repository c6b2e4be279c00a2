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
#include "acs/jet_selection.hpp"
#include "acs/messages.hpp"
#include "acs/phase_plane.hpp"
#include "acs/rate_observer.hpp"
#include "acs/reference.hpp"
#include "acs/units.hpp"

namespace acs {

//! What the csm vehicle needs beyond the law (fsw/README.md, "The CSM vehicle"), kept by that
//! vehicle; the ideal vehicle ignores it.
struct CsmConfig {
  Quat q_NP = Quat::Identity();  //!< platform to inertial: the IMU's alignment (REFSMMAT)
  //! The rate observer's gains; its design inertia is the controller's and its period the
  //! DAP's (rcs::kPeriod_s), whatever these two fields say.
  RateObserverConfig observer{};
  JetSelectionConfig jets{};
  JetLaw jet_law = JetLaw::Pd;  //!< the law's torque through the selection, or the phase plane
};

//! The law's part of a configuration: what the core keeps, whatever the vehicle.
struct LawConfig {
  ControllerConfig controller{};
  ReferenceConfig reference{};
};

//! What configure() takes: the law's part, kept by the core, and the vehicle's, kept by the
//! vehicle.
struct ComponentConfig {
  ControllerConfig controller{};
  ReferenceConfig reference{};
  CsmConfig csm{};
};

enum class Status : std::uint8_t { Ok, InvalidController, InvalidReference, InvalidVehicle };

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

//! What a step's accepted commands ask of the vehicle itself.
struct VehicleRequest {
  bool clear_counters = false;  //!< CLEAR_COUNTERS: its own counters too
  bool set_jets = false;        //!< SET_JET_ENABLE: the jets it may fire are jets_enabled
  JetMask jets_enabled = kAllJets;
};

//! What one sample tells the law: the attitude and rate it acts on, and when.
struct Estimate {
  std::uint64_t step = 0;
  double t_s = 0.0;                //!< [s]
  Quat q_NB = Quat::Identity();    //!< body to inertial
  Vec3 omega_BN_B = Vec3::Zero();  //!< [rad/s]
  double gimbal_rad = 0.0;    //!< [rad] the measured angle that must stay off ±90° (pitch, MGA)
  Gimbal231 gimbal_angles{};  //!< [rad] the IMU's, from the CDU counts (csm; the ideal has none)
};

//! How a sample was taken this step.
enum class Input : std::uint8_t {
  Valid,
  Invalid,  //!< rejected by the vehicle's checks, counted
  Missing,  //!< none arrived this period
  Ignored,  //!< its step is not newer than the last accepted one: not answered
};

//! What a step reports whatever the vehicle: telemetry and the responses to the ground
//! commands applied at this step.
struct StepReport {
  StepReport();           //!< the initializers below (out of line: one copy for every vehicle)
  bool answered = false;  //!< false when the sample was ignored or absent: publish no command
  Telemetry telemetry{};
  std::array<CommandResponse, ComponentLimits::kCommandsPerStep> responses{};
  std::size_t response_count = 0;
};

//! One step's result: the command for the sample of the same (run, step), and the report.
template <class Command>
struct StepOut : StepReport {
  Command command{};
};

//! The study's vehicle: the plant's state measured perfectly, a continuous torque out, 50 Hz.
class IdealVehicle {
 public:
  using Sample = StateIn;
  using Command = TorqueOut;

  //! Nothing of its own to configure; the gimbal error kind needs an IMU it does not have.
  static bool validConfig(const ComponentConfig& config) {
    return config.controller.error != ErrorKind::Gimbal;
  }
  void configure(const ComponentConfig& /*config*/) {}
  static void fillConfig(ComponentConfig& /*config*/) {}
  void reset() {}

  //! Checks a state (finite, unit quaternion within tolerance, rate bounded) and, if valid,
  //! makes it the estimate, renormalized; otherwise says why.
  static std::optional<StateRejectReason> accept(const StateIn& state, Estimate& estimate);

  static Command actuate(const Vec3& torque_B);
  //! The law's output: its torque.
  static Command actuateLaw(const ControlOutput& law) { return actuate(law.torque_B); }
  static Command off() { return actuate(Vec3::Zero()); }
  //! A bad or missing state holds the last torque until SAFE takes over.
  static Command hold(const Command& last) { return last; }
  //! SAFE damps the last valid rate, whatever this step brought (off before any).
  static bool dampsInSafe(Input /*input*/) { return true; }
  static Vec3 torqueOf(const Command& command) { return command.torque_B; }
  //! No events, counters or telemetry of its own.
  static void rejected(StateRejectReason /*reason*/, const Estimate& /*last_valid*/,
                       EventLog& /*events*/) {}
  static void accepted(EventLog& /*events*/) {}
  static void clearCounters(Telemetry& /*telemetry*/) {}
  static void countFirings(Telemetry& /*telemetry*/) {}
  //! No jets: SET_JET_ENABLE is refused.
  static constexpr bool kHasJets = false;
  static void enableJets(JetMask /*enabled*/) {}
};

//! What the component does the same for every vehicle, compiled once: validation of the
//! rest, modes, the reference and the law, ground commands, counters, events and telemetry.
//! Component<Vehicle> adds the vehicle's sample, command, sensor and actuator.
class ComponentCore {
 public:
  //! The events raised since the last drain, oldest first (fsw/README.md, "Events").
  DrainResult drainEvents(EventBatch& out) { return events_.drain(out); }

  Mode mode() const { return modeOf(state_); }

 protected:
  using Responses = std::array<CommandResponse, ComponentLimits::kCommandsPerStep>;

  //! Ok when the controller and the reference parts are valid, or which one is not.
  static Status checkLaw(const ComponentConfig& config);
  //! Takes the law's part of a configuration the checks accepted.
  void take(const ComponentConfig& config);
  //! All but the vehicle back to the just-configured state.
  void resetCore();

  //! Opens a step (stamped with the sample's run and step when one came); returns the
  //! previous step's fault bits.
  std::uint32_t beginStep(bool has_sample, std::uint32_t run, std::uint64_t step);
  //! Applies up to kCommandsPerStep ground commands, each answered once (SET_JET_ENABLE
  //! refused unless the vehicle has jets); what the accepted ones ask of the vehicle.
  VehicleRequest applyCommands(const CommandIn* commands, std::size_t count, bool has_jets,
                               Responses& responses, std::size_t& response_count);
  //! No sample this period: counted as stale.
  Input missing();
  //! True (counted, an event) when a sample's step is not newer than the last accepted one.
  bool ignored(std::uint64_t step);
  //! The vehicle's verdict on the sample of `step`: a rejection counted, or its estimate taken.
  Input judged(const std::optional<StateRejectReason>& reason, Estimate& next, std::uint64_t step);
  void acceptTarget(const TargetIn& target);
  void updateMode(Input input);
  //! The gimbal kind's AMGB angles, evaluated again from the estimate's when due.
  void refreshAmgb();
  //! The law on the latest estimate: its errors and torque demand [N·m], the errors in
  //! telemetry. Kept out of the vehicle's actuateLaw() so that SAFE's temporaries are not on
  //! the deepest stack path.
  [[gnu::noinline]] const ControlOutput& law();
  //! The gimbal flags of the latest estimate (their edges as events) and the mode.
  void finishStep(std::uint32_t previous_faults);
  //! The step's report: answered or not, and the telemetry.
  void report(bool answered, StepReport& out) const;

  bool configured() const { return configured_; }
  bool hasEstimate() const { return has_estimate_; }      //!< a valid sample since reset
  const Estimate& estimate() const { return estimate_; }  //!< from the last valid sample
  const AttitudeController& controller() const { return controller_; }  //!< the law in force
  const LawConfig& lawConfig() const { return law_config_; }            //!< as configured
  Telemetry& telemetry() { return telemetry_; }  //!< this step's, filled as it goes
  EventLog& events() { return events_; }

 private:
  //! One command answered; what it asks of the vehicle added to `request`.
  void apply(const CommandIn& command, bool has_jets, Responses& responses,
             std::size_t& response_count, VehicleRequest& request);
  void applyAction(const CommandAction& action);
  //! The mode table's rule for `event` in the state in force: its action done, its state taken.
  void transition(ModeEvent event, ModeCause cause);

  // Largest alignment first, so that the object carries no padding to speak of.
  Quat q_hold_ = Quat::Identity();  //!< STANDBY: the attitude held
  Quat q_NP_ = Quat::Identity();    //!< the platform's alignment, for the gimbal kind's angles
  Estimate estimate_{};             //!< from the last valid sample
  LawConfig law_config_{};          //!< as configured; a new run starts from it
  ReferenceGenerator reference_{};
  std::uint64_t safe_since_step_ = 0;
  Gimbal231 amgb_at_{};      //!< [rad] where the gimbal kind's AMGB was last evaluated
  double amgb_due_s_ = 0.0;  //!< [s] when it is evaluated again
  CommandDispatcher dispatcher_{};
  Telemetry telemetry_{};
  AttitudeController controller_{};  //!< the law in force (ground may change its gains)
  ControlOutput law_output_{};       //!< the last law() (a member: off the step's stack)
  EventLog events_{};
  std::uint32_t bad_in_row_ = 0;
  std::uint32_t good_in_row_ = 0;
  bool configured_ = false;
  ModeState state_ = ModeState::Standby;
  bool has_estimate_ = false;  //!< a valid sample was accepted since reset
  bool has_target_ = false;
  bool attitude_valid_ = false;  //!< the latest sample was valid
  bool amgb_valid_ = false;      //!< the gimbal kind's AMGB evaluated since reset
};

template <class Vehicle>
class Component : public ComponentCore {
 public:
  using Sample = typename Vehicle::Sample;
  using Command = typename Vehicle::Command;
  using Out = StepOut<Command>;

  //! Validates and applies the configuration (the vehicle's part by the vehicle), then
  //! resets; on error keeps the old one.
  Status configure(const ComponentConfig& config);

  //! One period. sample == nullptr: none arrived. newTarget: a target just received.
  //! commands: up to kCommandsPerStep ground commands, applied first, each answered once.
  Out step(const Sample* sample, const TargetIn* newTarget, const CommandIn* commands = nullptr,
           std::size_t command_count = 0);

  //! Back to the just-configured state (a new run).
  void reset();

  //! The configuration in force as configured: the law's part and the vehicle's. A template
  //! so that the library's explicit instantiation leaves it to the host tools that call it.
  template <class V = Vehicle>
  ComponentConfig config() const {
    ComponentConfig c;
    c.controller = lawConfig().controller;
    c.reference = lawConfig().reference;
    vehicle_.fillConfig(c);
    return c;
  }

  const Vehicle& vehicle() const { return vehicle_; }  //!< its sensor and actuator state

 private:
  Input accept(const Sample* sample);
  void actuate(Input input);

  Vehicle vehicle_{};
  Command command_{};
};

extern template class Component<IdealVehicle>;

//! The study's component.
using AttitudeControlComponent = Component<IdealVehicle>;

}  // namespace acs
