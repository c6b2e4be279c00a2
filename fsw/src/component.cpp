#include "acs/component.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acs/so3.hpp"

namespace acs {

namespace {
void saturatingIncrement(std::uint32_t& counter) {
  if (counter < std::numeric_limits<std::uint32_t>::max()) {
    ++counter;
  }
}

double number(std::uint8_t code) { return static_cast<double>(code); }

//! Gimbal flags of an angle that must stay away from ±90° (3-2-1 pitch, or the IMU's MGA).
std::uint32_t gimbalFlagsOf(double angle_rad) {
  const double a = std::fabs(angle_rad);
  std::uint32_t flags = 0;
  if (a > ComponentLimits::kGimbalWarningAngle) {
    flags |= fault::kGimbalWarning;
  }
  if (a > ComponentLimits::kGimbalAlarmAngle) {
    flags |= fault::kGimbalAlarm;
  }
  return flags;
}

//! Why a target cannot be taken, or nothing.
std::optional<TargetRejectReason> targetProblem(const TargetIn& t, double norm) {
  if (!std::isfinite(norm) || !t.omega_DN_D.allFinite() || !t.omega_dot_DN_D.allFinite()) {
    return TargetRejectReason::NonFinite;
  }
  if (norm < ComponentLimits::kMinTargetNorm) {
    return TargetRejectReason::TooSmall;
  }
  if (t.omega_DN_D.norm() > ComponentLimits::kMaxRate) {
    return TargetRejectReason::TooFast;
  }
  if (t.omega_dot_DN_D.norm() > ComponentLimits::kMaxTargetAccel) {
    return TargetRejectReason::AccelTooHigh;
  }
  return std::nullopt;
}
}  // namespace

std::optional<StateRejectReason> IdealVehicle::accept(const StateIn& state,
                                                      Estimate& estimate) const {
  if (!(std::isfinite(state.t_s) && state.q_NB.coeffs().allFinite() &&
        state.omega_BN_B.allFinite())) {
    return StateRejectReason::NonFinite;
  }
  const double norm = state.q_NB.norm();
  if (std::fabs(norm - 1.0) > ComponentLimits::kQuatNormTolerance) {
    return StateRejectReason::NotUnit;
  }
  if (!(state.omega_BN_B.norm() <= ComponentLimits::kMaxRate)) {
    return StateRejectReason::TooFast;
  }
  estimate.t_s = state.t_s;
  estimate.q_NB = Quat(state.q_NB.coeffs() / norm);
  estimate.omega_BN_B = state.omega_BN_B;
  estimate.gimbal_rad = toEuler321(estimate.q_NB).pitch;
  return std::nullopt;
}

TorqueOut IdealVehicle::actuate(const Vec3& torque_B) const {
  TorqueOut out;
  out.torque_B = torque_B;
  return out;
}

template <class Vehicle>
Status Component<Vehicle>::configure(const ComponentConfig& config) {
  if (!validControllerConfig(config.controller)) {
    return Status::InvalidController;
  }
  if (!validReferenceConfig(config.reference)) {
    return Status::InvalidReference;
  }
  config_ = config;
  vehicle_.configure(config);
  configured_ = true;
  reset();
  return Status::Ok;
}

template <class Vehicle>
void Component<Vehicle>::reset() {
  controller_.configure(config_.controller);
  reference_ = ReferenceGenerator{};
  reference_.configure(config_.reference);
  vehicle_.reset();
  dispatcher_.reset();
  events_.reset();
  mode_ = Mode::Standby;
  nominal_ = Mode::Standby;
  safe_commanded_ = false;
  has_estimate_ = false;
  has_target_ = false;
  attitude_valid_ = false;
  estimate_ = Estimate{};
  q_hold_ = Quat::Identity();
  bad_in_row_ = 0;
  good_in_row_ = 0;
  safe_since_step_ = 0;
  imu_lost_raised_ = false;
  command_ = vehicle_.off();
  telemetry_ = Telemetry{};
}

template <class Vehicle>
typename Component<Vehicle>::Out Component<Vehicle>::step(const Sample* sample,
                                                          const TargetIn* newTarget,
                                                          const CommandIn* commands,
                                                          std::size_t command_count) {
  const std::uint32_t previous_faults = telemetry_.faults;
  telemetry_.faults = 0;
  if (sample != nullptr) {
    telemetry_.run = sample->run;
    telemetry_.step = sample->step;
  }
  events_.beginStep(telemetry_.run, telemetry_.step);
  Out out;
  for (std::size_t i = 0; i < std::min(command_count, ComponentLimits::kCommandsPerStep); ++i) {
    apply(commands[i], out);
  }
  Input input = Input::Missing;
  if (configured_) {
    input = accept(sample);
    if (newTarget != nullptr) {
      acceptTarget(*newTarget);
    }
    if (input != Input::Ignored) {
      updateMode(input);
      actuate(input);
    }
    telemetry_.faults |= has_estimate_ ? gimbalFlagsOf(estimate_.gimbal_rad) : 0U;
    raiseGimbalEdges(previous_faults);
  } else {
    telemetry_.faults |= fault::kNotConfigured;
  }
  telemetry_.mode = mode_;
  telemetry_.torque_B = vehicle_.torqueOf(command_);

  out.answered = sample != nullptr && input != Input::Ignored;
  out.command = command_;
  out.command.run = telemetry_.run;
  out.command.step = telemetry_.step;
  out.telemetry = telemetry_;
  return out;
}

template <class Vehicle>
Input Component<Vehicle>::accept(const Sample* sample) {
  if (sample == nullptr) {
    saturatingIncrement(telemetry_.stale_steps);
    telemetry_.faults |= fault::kStateMissing;
    attitude_valid_ = false;
    return Input::Missing;
  }
  if (has_estimate_ && sample->step <= estimate_.step) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateIgnored;
    events_.rejected(Streak::State, number(static_cast<std::uint8_t>(StateRejectReason::NotNewer)),
                     static_cast<double>(sample->step));
    return Input::Ignored;
  }
  Estimate next = estimate_;
  if (const auto reason = vehicle_.accept(*sample, next)) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateRejected;
    events_.rejected(Streak::State, number(static_cast<std::uint8_t>(*reason)),
                     static_cast<double>(sample->step));
    if (*reason == StateRejectReason::ImuInvalid && !imu_lost_raised_) {
      events_.raise(EventId::ImuLost,
                    {estimate_.gimbal_rad, static_cast<double>(estimate_.step), 0.0, 0.0});
      imu_lost_raised_ = true;
    }
    attitude_valid_ = false;
    return Input::Invalid;
  }
  events_.accepted(Streak::State);
  next.step = sample->step;
  estimate_ = next;
  if (!has_estimate_) {
    q_hold_ = estimate_.q_NB;
  }
  has_estimate_ = true;
  attitude_valid_ = true;
  return Input::Valid;
}

template <class Vehicle>
void Component<Vehicle>::acceptTarget(const TargetIn& target) {
  const double norm = target.q_ND.norm();
  if (const auto reason = targetProblem(target, norm)) {
    saturatingIncrement(telemetry_.rejected_targets);
    telemetry_.faults |= fault::kTargetRejected;
    events_.rejected(Streak::Target, number(static_cast<std::uint8_t>(*reason)),
                     static_cast<double>(target.seq));
    return;
  }
  events_.accepted(Streak::Target);
  Reference r;
  r.q_ND = Quat(target.q_ND.coeffs() / norm);
  r.omega_DN_D = target.omega_DN_D;
  r.omega_dot_DN_D = target.omega_dot_DN_D;
  reference_.configure(config_.reference);
  // A slew starts from where the body is now; before any sample, from the target itself.
  reference_.command(r, has_estimate_ ? estimate_.q_NB : r.q_ND, estimate_.t_s);
  has_target_ = true;
  nominal_ = Mode::Track;
}

template <class Vehicle>
void Component<Vehicle>::apply(const CommandIn& command, Out& out) {
  CommandContext context;
  context.run = telemetry_.run;
  context.step = telemetry_.step;
  context.configured = configured_;
  context.mode = mode_;
  context.attitude_valid = attitude_valid_;
  context.has_target = has_target_;
  context.controller = controller_.config();
  const CommandResult result = dispatcher_.dispatch(command, context);
  applyAction(result.action);
  const bool ok = result.response.status == CommandStatus::Ok;
  saturatingIncrement(ok ? telemetry_.commands_accepted : telemetry_.commands_rejected);
  raiseCommandEvent(events_, result.response);
  out.responses[out.response_count++] = result.response;
}

template <class Vehicle>
void Component<Vehicle>::applyAction(const CommandAction& a) {
  switch (a.kind) {
    case CommandAction::Kind::None:
      break;
    case CommandAction::Kind::SetMode:
      safe_commanded_ = a.mode == Mode::Safe;
      if (a.mode == Mode::Standby) {
        q_hold_ = estimate_.q_NB;
        has_target_ = false;
      }
      nominal_ = a.mode == Mode::Safe ? nominal_ : a.mode;
      setMode(a.mode, ModeCause::Command);
      break;
    case CommandAction::Kind::SlewTo: {
      ReferenceConfig slew = config_.reference;
      slew.kind = ReferenceKind::Slew;
      slew.slew_rate_max = a.slew_rate;
      slew.slew_accel_max = a.slew_accel;
      reference_.configure(slew);
      Reference r;
      r.q_ND = a.q_ND;
      reference_.command(r, estimate_.q_NB, estimate_.t_s);
      has_target_ = true;
      nominal_ = Mode::Track;
      setMode(Mode::Track, ModeCause::Command);
      break;
    }
    case CommandAction::Kind::SetController:
      controller_.configure(a.controller);
      break;
    case CommandAction::Kind::ClearCounters:
      telemetry_.rejected_states = 0;
      telemetry_.rejected_targets = 0;
      telemetry_.stale_steps = 0;
      telemetry_.commands_accepted = 0;
      telemetry_.commands_rejected = 0;
      telemetry_.jet_firings = 0;
      break;
  }
}

template <class Vehicle>
void Component<Vehicle>::setMode(Mode mode, ModeCause cause) {
  if (mode == mode_) {
    return;
  }
  ModeTransition t;
  t.from = mode_;
  t.to = mode;
  t.cause = cause;
  t.bad_in_row = bad_in_row_;
  t.has_attitude = has_estimate_;
  t.steps_in_safe = mode_ == Mode::Safe ? telemetry_.step - safe_since_step_ : 0;
  raiseModeChange(events_, t);
  safe_since_step_ = mode == Mode::Safe ? telemetry_.step : safe_since_step_;
  mode_ = mode;
}

template <class Vehicle>
void Component<Vehicle>::updateMode(Input input) {
  if (input == Input::Valid) {
    saturatingIncrement(good_in_row_);
    bad_in_row_ = 0;
  } else {
    saturatingIncrement(bad_in_row_);
    good_in_row_ = 0;
  }
  if (bad_in_row_ >= ComponentLimits::kBadToSafe || safe_commanded_) {
    setMode(Mode::Safe, safe_commanded_ ? ModeCause::Command : ModeCause::Inputs);
  } else if (mode_ != Mode::Safe || good_in_row_ >= ComponentLimits::kGoodToTrack) {
    setMode(nominal_, ModeCause::Inputs);
  }
}

template <class Vehicle>
void Component<Vehicle>::actuate(Input input) {
  if (mode_ == Mode::Safe) {
    command_ = has_estimate_ && vehicle_.dampsInSafe(input)
                   ? vehicle_.actuate(controller_.rateDamping(estimate_.omega_BN_B))
                   : vehicle_.off();
  } else if (input != Input::Valid) {
    command_ = vehicle_.hold(command_);
  } else {
    track();
  }
  vehicle_.countFirings(command_, telemetry_);
}

template <class Vehicle>
void Component<Vehicle>::track() {
  const Reference ref = has_target_ ? reference_.at(estimate_.t_s) : Reference{q_hold_};
  const ControlOutput u = controller_.update(estimate_.q_NB, estimate_.omega_BN_B, ref);
  telemetry_.attitude_error = u.attitude_error;
  telemetry_.rate_error = u.rate_error;
  telemetry_.error_angle = u.error_angle;
  telemetry_.omega_est_B = estimate_.omega_BN_B;
  command_ = vehicle_.actuate(u.torque_B);
}

template <class Vehicle>
void Component<Vehicle>::raiseGimbalEdges(std::uint32_t previous_faults) {
  acs::raiseGimbalEdges(events_, previous_faults, telemetry_.faults, estimate_.gimbal_rad);
}

template class Component<IdealVehicle>;

}  // namespace acs
