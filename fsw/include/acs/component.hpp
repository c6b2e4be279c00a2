// The attitude-control component (SPEC §7): configure once, step() once per period.
// All state lives in the object; no heap, no exceptions, no I/O, no clock.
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

struct StepOut {
  bool answered = false;  //!< false when the state was ignored or absent: publish no torque
  TorqueOut torque{};
  Telemetry telemetry{};
};

//! Thresholds of SPEC §7.
struct ComponentLimits {
  static constexpr double kQuatNormTolerance = 1e-3;
  static constexpr double kMaxRate = 10.0;  //!< [rad/s]
  static constexpr double kMinTargetNorm = 0.5;
  static constexpr double kMaxTargetAccel = 10.0;   //!< [rad/s²] bound on omega_dot_d
  static constexpr std::uint32_t kBadToSafe = 5;    //!< consecutive invalid or missing states
  static constexpr std::uint32_t kGoodToTrack = 3;  //!< consecutive valid states to leave SAFE
  static constexpr double kGimbalWarningPitch = 70.0 * kRadPerDeg;
  static constexpr double kGimbalAlarmPitch = 85.0 * kRadPerDeg;
};

class AttitudeControlComponent {
 public:
  //! Validates and applies the configuration, then resets; on error keeps the old one.
  Status configure(const ComponentConfig& config);

  //! One period. state == nullptr: no new state arrived. newTarget: a target just received.
  StepOut step(const StateIn* state, const TargetIn* newTarget);

  //! Back to the just-configured state (a new run).
  void reset();

  Mode mode() const { return mode_; }
  const ComponentConfig& config() const { return config_; }

 private:
  enum class Input : std::uint8_t { Valid, Invalid, Missing, Ignored };

  Input acceptState(const StateIn* state);
  void acceptTarget(const TargetIn& target);
  void updateMode(Input input);
  void computeTorque(Input input);
  std::uint32_t gimbalFlags() const;

  ComponentConfig config_{};
  bool configured_ = false;
  AttitudeController controller_{};
  ReferenceGenerator reference_{};

  Mode mode_ = Mode::Standby;
  bool has_state_ = false;  //!< a valid state was accepted since reset
  bool has_target_ = false;
  StateIn last_state_{};            //!< the last valid state, renormalized
  Quat q_hold_ = Quat::Identity();  //!< STANDBY: the first valid attitude
  std::uint32_t bad_in_row_ = 0;
  std::uint32_t good_in_row_ = 0;
  Telemetry telemetry_{};
};

}  // namespace acs
