#include "acs/component.hpp"

#include <cmath>
#include <limits>

namespace acs {

namespace {
void saturatingIncrement(std::uint32_t& counter) {
  if (counter < std::numeric_limits<std::uint32_t>::max()) {
    ++counter;
  }
}

//! Gimbal flags of an angle that must stay away from ±90° (3-2-1 pitch, or the IMU's MGA),
//! given as its sine.
std::uint32_t gimbalFlagsOfSine(double sine) {
  const double s = std::fabs(sine);
  std::uint32_t flags = 0;
  if (s > std::sin(ComponentLimits::kGimbalWarningAngle)) {
    flags |= fault::kGimbalWarning;
  }
  if (s > std::sin(ComponentLimits::kGimbalAlarmAngle)) {
    flags |= fault::kGimbalAlarm;
  }
  return flags;
}
}  // namespace

bool IdealVehicle::accept(const StateIn& state, Estimate& estimate) const {
  const bool finite =
      std::isfinite(state.t_s) && state.q_NB.coeffs().allFinite() && state.omega_BN_B.allFinite();
  const double norm = finite ? state.q_NB.norm() : 0.0;
  if (!finite || std::fabs(norm - 1.0) > ComponentLimits::kQuatNormTolerance ||
      !(state.omega_BN_B.norm() <= ComponentLimits::kMaxRate)) {
    return false;
  }
  estimate.t_s = state.t_s;
  estimate.q_NB = Quat(state.q_NB.coeffs() / norm);
  estimate.omega_BN_B = state.omega_BN_B;
  return true;
}

TorqueOut IdealVehicle::actuate(const Vec3& torque_B) const {
  TorqueOut out;
  out.torque_B = torque_B;
  return out;
}

std::uint32_t IdealVehicle::gimbalFlags(const Estimate& estimate) const {
  // |pitch| > limit  <=>  |sin pitch| > sin(limit), with sin pitch = 2(wy − xz).
  const Quat& q = estimate.q_NB;
  return gimbalFlagsOfSine(2.0 * (q.w() * q.y() - q.x() * q.z()));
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
  controller_.configure(config.controller);
  vehicle_.configure(config);
  configured_ = true;
  reset();
  return Status::Ok;
}

template <class Vehicle>
void Component<Vehicle>::reset() {
  reference_ = ReferenceGenerator{};
  reference_.configure(config_.reference);
  vehicle_.reset();
  mode_ = Mode::Standby;
  has_estimate_ = false;
  has_target_ = false;
  estimate_ = Estimate{};
  q_hold_ = Quat::Identity();
  bad_in_row_ = 0;
  good_in_row_ = 0;
  command_ = vehicle_.off();
  telemetry_ = Telemetry{};
}

template <class Vehicle>
typename Component<Vehicle>::Out Component<Vehicle>::step(const Sample* sample,
                                                          const TargetIn* newTarget) {
  telemetry_.faults = 0;
  if (sample != nullptr) {
    telemetry_.run = sample->run;
    telemetry_.step = sample->step;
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
    telemetry_.faults |= has_estimate_ ? vehicle_.gimbalFlags(estimate_) : 0U;
  } else {
    telemetry_.faults |= fault::kNotConfigured;
  }
  telemetry_.mode = mode_;
  telemetry_.torque_B = vehicle_.torqueOf(command_);

  Out out;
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
    return Input::Missing;
  }
  if (has_estimate_ && sample->step <= estimate_.step) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateIgnored;
    return Input::Ignored;
  }
  Estimate next = estimate_;
  if (!vehicle_.accept(*sample, next)) {
    saturatingIncrement(telemetry_.rejected_states);
    telemetry_.faults |= fault::kStateRejected;
    return Input::Invalid;
  }
  next.step = sample->step;
  estimate_ = next;
  if (!has_estimate_) {
    q_hold_ = estimate_.q_NB;
  }
  has_estimate_ = true;
  return Input::Valid;
}

template <class Vehicle>
void Component<Vehicle>::acceptTarget(const TargetIn& target) {
  const double norm = target.q_ND.norm();
  const bool valid = std::isfinite(norm) && norm >= ComponentLimits::kMinTargetNorm &&
                     target.omega_DN_D.allFinite() && target.omega_dot_DN_D.allFinite() &&
                     target.omega_DN_D.norm() <= ComponentLimits::kMaxRate &&
                     target.omega_dot_DN_D.norm() <= ComponentLimits::kMaxTargetAccel;
  if (!valid) {
    saturatingIncrement(telemetry_.rejected_targets);
    telemetry_.faults |= fault::kTargetRejected;
    return;
  }
  Reference r;
  r.q_ND = Quat(target.q_ND.coeffs() / norm);
  r.omega_DN_D = target.omega_DN_D;
  r.omega_dot_DN_D = target.omega_dot_DN_D;
  // A slew starts from where the body is now; before any sample, from the target itself.
  reference_.command(r, has_estimate_ ? estimate_.q_NB : r.q_ND, estimate_.t_s);
  has_target_ = true;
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
  const Mode nominal = has_target_ ? Mode::Track : Mode::Standby;
  if (bad_in_row_ >= ComponentLimits::kBadToSafe) {
    mode_ = Mode::Safe;
  } else if (mode_ != Mode::Safe || good_in_row_ >= ComponentLimits::kGoodToTrack) {
    mode_ = nominal;
  }
}

template <class Vehicle>
void Component<Vehicle>::actuate(Input input) {
  if (mode_ == Mode::Safe) {
    command_ = has_estimate_ && vehicle_.dampsInSafe(input)
                   ? vehicle_.actuate(controller_.rateDamping(estimate_.omega_BN_B))
                   : vehicle_.off();
    return;
  }
  if (input != Input::Valid) {
    command_ = vehicle_.hold(command_);
    return;
  }
  Reference ref;
  if (has_target_) {
    ref = reference_.at(estimate_.t_s);
  } else {
    ref.q_ND = q_hold_;
  }
  const ControlOutput u = controller_.update(estimate_.q_NB, estimate_.omega_BN_B, ref);
  telemetry_.attitude_error = u.attitude_error;
  telemetry_.rate_error = u.rate_error;
  telemetry_.error_angle = u.error_angle;
  telemetry_.omega_est_B = estimate_.omega_BN_B;
  command_ = vehicle_.actuate(u.torque_B);
}

template class Component<IdealVehicle>;

}  // namespace acs
