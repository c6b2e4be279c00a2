// The attitude-control component (fsw/README.md, "The component"): configure once, step()
// once per period. One class template for every vehicle: the vehicle brings its sensor (what
// a sample is and how it becomes the attitude and rate the law uses) and its actuator (what the
// torque demand becomes); validation of the rest, modes, the reference, the law, counters and
// telemetry are the component's, the same for all. All state lives in the object; no heap, no
// exceptions, no I/O, no clock.
#pragma once

#include <cstdint>

#include "acs/controller.hpp"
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
};

//! What one sample tells the law: the attitude and rate it acts on, and when.
struct Estimate {
  std::uint64_t step = 0;
  double t_s = 0.0;                //!< [s]
  Quat q_NB = Quat::Identity();    //!< body to inertial
  Vec3 omega_BN_B = Vec3::Zero();  //!< [rad/s]
};

//! How a sample was taken this step.
enum class Input : std::uint8_t {
  Valid,
  Invalid,  //!< rejected by the vehicle's checks, counted
  Missing,  //!< none arrived this period
  Ignored,  //!< its step is not newer than the last accepted one: not answered
};

//! One step's result: the command for the sample of the same (run, step), and telemetry.
template <class Command>
struct StepOut {
  bool answered = false;  //!< false when the sample was ignored or absent: publish no command
  Command command{};
  Telemetry telemetry{};
};

//! The study's vehicle: the plant's state measured perfectly, a continuous torque out, 50 Hz.
class IdealVehicle {
 public:
  using Sample = StateIn;
  using Command = TorqueOut;

  void configure(const ComponentConfig&) {}
  void reset() {}

  //! Checks a state (finite, unit quaternion within tolerance, rate bounded) and, if valid,
  //! makes it the estimate, renormalized.
  bool accept(const StateIn& state, Estimate& estimate) const;

  Command actuate(const Vec3& torque_B) const;
  Command off() const { return actuate(Vec3::Zero()); }
  //! A bad or missing state holds the last torque until SAFE takes over.
  Command hold(const Command& last) const { return last; }
  //! SAFE damps the last valid rate, whatever this step brought (off before any).
  bool dampsInSafe(Input) const { return true; }
  Vec3 torqueOf(const Command& command) const { return command.torque_B; }
  //! Gimbal flags from the measured 3-2-1 pitch (the middle angle).
  std::uint32_t gimbalFlags(const Estimate& estimate) const;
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
  Out step(const Sample* sample, const TargetIn* newTarget);

  //! Back to the just-configured state (a new run).
  void reset();

  Mode mode() const { return mode_; }
  const ComponentConfig& config() const { return config_; }

 private:
  Input accept(const Sample* sample);
  void acceptTarget(const TargetIn& target);
  void updateMode(Input input);
  void actuate(Input input);

  ComponentConfig config_{};
  bool configured_ = false;
  Vehicle vehicle_{};
  AttitudeController controller_{};
  ReferenceGenerator reference_{};

  Mode mode_ = Mode::Standby;
  bool has_estimate_ = false;  //!< a valid sample was accepted since reset
  bool has_target_ = false;
  Estimate estimate_{};             //!< from the last valid sample
  Quat q_hold_ = Quat::Identity();  //!< STANDBY: the first valid attitude
  std::uint32_t bad_in_row_ = 0;
  std::uint32_t good_in_row_ = 0;
  Command command_{};
  Telemetry telemetry_{};
};

extern template class Component<IdealVehicle>;

//! The study's component.
using AttitudeControlComponent = Component<IdealVehicle>;

}  // namespace acs
